/* Modified dynamic boundaries (mDBC: English et al. 2022):
 * each boundary particle b has a ghost node g, its mirror across the wall's
 * interface into the fluid; before every force sweep the fluid's density
 * at g and its gradient come from a first-order consistent kernel
 * interpolation of the fluid particles around g,
 *   sum_j V_j [W, (r_j - g) W; grad W, (r_j - g) (x) grad W] [rho_g; grad rho]
 *     = sum_j V_j rho_j [W; grad W],
 * which is exact for a linear density field, and b takes
 *   rho_b = rho_g + (r_b - g) . grad rho,
 * never below rho0 (as the dynamic boundaries' own correction), and its
 * pressure from the equation of state. Where the system is singular (few
 * fluid neighbours) the Shepard value rho_g alone; with no fluid around g,
 * rho0. The velocity at g comes from the same interpolation, and for the
 * force sweep b takes v_b = 2 v_wall - v_g (no_slip), or that along the
 * wall's normals and v_g along the wall (free_slip); the boundary
 * particles then act in the pair sums as with dynamic boundaries
 * (pair_dynamic.h), in every term, as mirror particles would.
 *
 * Ghost nodes for a box container (the boundary particles all within a few
 * spacings of the sides of their bounding box: floor, and walls at both
 * ends in x, and in y in 3D; the top open): the interface of a side lies
 * half a layer inside its innermost layer (its layers as far apart as its
 * innermost two), and a particle is mirrored across each face it lies
 * behind (a corner's across two). Other geometries are refused by name
 * until the generator writes normals for them, and so is a boundary
 * thinner than the kernel's support (the legacy generator's two staggered
 * layers): the fluid next to it would lack the neighbours the ghosts'
 * pressure needs. */
#ifndef SPH_MDBC_H
#define SPH_MDBC_H

#include "../run.h"

/* The ghost nodes of the run's boundary particles, from their positions in
 * storage order (after the cell set-up, which orders them); refuses a case
 * whose boundary is not a box container or has moving boundaries. */
enum sph_status mdbc_setup(struct sph_run *run, struct sph_err *err);
void mdbc_free(struct sph_run *run);
/* Every boundary particle's density and pressure from its ghost node, and
 * its velocity from the ghost's (no-slip or free-slip): after the cell
 * lists are built, before the force sweep; mdbc_restore gives the boundary
 * back the wall's velocity after the sweep, so that nothing else (the
 * integrators, the output) sees the mirrored one. */
void mdbc_update(struct sph_run *run);
void mdbc_restore(struct sph_run *run);
/* What mdbc_update gives boundary particle i (0-based, storage order): its
 * density (never below rho0) and the velocity the fluid sees; returns as
 * mdbc_density_at. */
int mdbc_state(const struct sph_run *run, size_t i, sph_real *rho, sph_real vb[SPH_DIM]);
/* The density the interpolation gives at a boundary particle at r whose
 * ghost node is g (positions x, [y,] z), from the fluid in the cell lists;
 * returns 2 (first order), 1 (Shepard) or 0 (no fluid: rho0). */
int mdbc_density_at(const struct sph_run *run, const sph_pos g[3], const sph_pos r[3],
                    sph_real *rho);

#endif
