/* Density diffusion in the continuity equation (issue 15), on pairs of two
 * fluid particles (with dynamic boundaries the boundary particles' density
 * follows the fluid's and is not diffused, as in DualSPHysics). Beside
 * dynamic boundaries without mDBC (par.dd_walls) a fluid particle with a
 * boundary particle within 2h takes none (DualSPHysics's rule for DBC):
 * the wall holds the fluid off by the density the fluid next to it builds
 * up, which the diffusion would spread into the fluid beyond (measured
 * with Fourtakas's term: Case1 lost 38 particles through the walls by
 * t = 3 s, 1 with the rule, as many as without diffusion; SPHERIC test 2
 * at 20 layers 15 by t = 0.9 s, none with it, and at 30 layers 427 by
 * t = 0.84 s). mDBC gives the wall its density from the fluid's, so there
 * every fluid particle takes it.
 *   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j
 * Molteni & Colagrossi (2009):
 *   psi_ij = 2 (rho_j - rho_i) (r_j - r_i) / |r_ij|^2
 * Fourtakas et al. (2019): rho_j - rho_i less its hydrostatic value,
 *   rho0 [(1 + rho0 g z_ij / B)^(1/gamma) - 1],  z_ij = z_i - z_j (Tait),
 * so that a fluid at rest is not diffused towards uniform density.
 * Antuono et al. (2010), delta-SPH: Molteni's psi less the renormalised
 * density gradients of both particles (density_gradient.h),
 *   psi_ij = 2 (rho_j - rho_i) (r_j - r_i) / |r_ij|^2 - (<grad rho>_i + <grad rho>_j),
 * which vanishes, pair by pair, on a linear density field (hydrostatic
 * water's included, so no correction of Fourtakas's kind is needed).
 *
 * With r_ij = r_i - r_j (the pair's dr) and s = dr . grad W / |dr|^2 as
 * each side sees the gradient (the kernel's f without KGC):
 *   D_i = delta h c0 V_j 2 (rho_i - rho_j + H( z_ij)) s_i
 *   D_j = delta h c0 V_i 2 (rho_j - rho_i + H(-z_ij)) s_j
 * H = 0 for Molteni. V = m/rho from the gathered sums: rho_i and rho_j are
 * (S +- D)/2 with S = rho_i + rho_j and D = rho_i - rho_j, so one division
 * serves both sides: V_j s_i = m_j rho_i dot_i 4/(rr2 (S^2 - D^2)).
 *
 * H is a power series (diffusion_setup, density_diffusion.c) in x = a z_ij,
 * a = rho0 g / B: |x| <= a 2h is small for any weakly compressible run, the
 * series is exact to rounding there (checked at set-up), and unlike pow it
 * vectorises. Its odd and even parts give H(x) and H(-x) at once. */
#ifndef SPH_DENSITY_DIFFUSION_H
#define SPH_DENSITY_DIFFUSION_H

#include "../pair/pair_terms.h"

/* the series' terms (density_diffusion.c checks that they suffice) */
#define DD_SERIES_TERMS 16

/* The run's constants of the term (sph_params dd_*), after params_derive;
 * refuses, naming PHYSICS (path), what the term cannot do with the case:
 * no reference sound speed; Fourtakas's correction without Tait, or with
 * a sound speed too low for the series. */
enum sph_status diffusion_setup(struct sph_run *run, const char *path, struct sph_err *err);

/* whether the run's diffusion leaves the fluid beside its walls alone
 * (par.dd_walls): density diffusion with dynamic boundaries, no mDBC */
static inline int diffusion_beside_walls(const struct sph_run *run)
{
    return SPH_OPT(run, density_diffusion) != DENSITY_DIFFUSION_NONE &&
           SPH_OPT(run, boundary) == BOUNDARY_DYNAMIC && SPH_OPT(run, mdbc) == MDBC_NONE;
}

/* dd_inner of every particle from the current positions (par.dd_walls):
 * 1 for a fluid particle with no boundary particle closer than 2h, 0 for
 * the others and the boundary particles. */
void diffusion_inner(struct sph_run *run);

/* H(x)/rho0 and H(-x)/rho0 from the series c[k] x^(k+1), k < 16 */
SPH_PAIR_FN void diffusion_hydrostatic(const struct sph_params *k, sph_real x, sph_real *hp,
                                       sph_real *hm)
{
    const sph_real y = x * x;
    const sph_real *c = k->dd_series;
    /* odd powers x^1, x^3, ..: c[0], c[2], ..; even x^2, x^4, ..: c[1], c[3], .. */
    sph_real odd = c[14], even = c[15];
    for (int q = 12; q >= 0; q -= 2) {
        odd = odd * y + c[q];
        even = even * y + c[q + 1];
    }
    odd *= x;
    even *= y;
    *hp = even + odd;
    *hm = even - odd;
}

SPH_PAIR_FN void density_diffusion_term(const struct sph_params *k, const struct pair_geom *g,
                                        struct pair_io *c)
{
    const sph_real s = PAIR_IN(c, RHO_SUM), d = PAIR_IN(c, DRHO);
    const sph_real dot_i = (sph_real)(g->drx * g->frx SPH_3D(+g->dry * g->fry) + g->drz * g->frz);
    const sph_real dot_j =
        (sph_real)(g->drx * g->frxj SPH_3D(+g->dry * g->fryj) + g->drz * g->frzj);
    /* dd_coef = 8 delta h c0: 2 delta h c0 x 4/(rr2 (S^2 - D^2)); 0 unless both are fluid */
    const sph_real q = c->fluid_pair * k->dd_coef / (g->rr2 * (s * s - d * d));
    /* Molteni's a is 0: x = 0 gives H = 0 exactly, and no branch */
    sph_real hp, hm;
    diffusion_hydrostatic(k, k->dd_a * (sph_real)g->drz, &hp, &hm);
    const sph_real rho_i = R(0.5) * (s + d), rho_j = R(0.5) * (s - d);
    /* delta-SPH: less (G_i + G_j) . grad W V_other, G the renormalised
     * gradients; q rr2/2 = 4 delta h c0/(S^2 - D^2), as for Molteni's
     * part. 0 for the other members (their inputs are not gathered) */
    sph_real gi = R(0.0), gj = R(0.0);
    if (k->dd_dsph) {
        const sph_real half = R(0.5) * g->rr2;
        const sph_real gx = PAIR_IN(c, DGX_SUM), gz = PAIR_IN(c, DGZ_SUM);
        SPH_3D(const sph_real gy = PAIR_IN(c, DGY_SUM);)
        gi = half * (gx * g->frx SPH_3D(+gy * g->fry) + gz * g->frz);
        gj = half * (gx * g->frxj SPH_3D(+gy * g->fryj) + gz * g->frzj);
    }
    /* beside dynamic boundaries, only where the particle has no boundary
     * neighbour (its dd_inner; the inputs are 0 for the other runs) */
    const sph_real qi = k->dd_walls ? q * PAIR_IN(c, DDI_I) : q;
    const sph_real qj = k->dd_walls ? q * PAIR_IN(c, DDI_J) : q;
    PAIR_PUT_I(c, RHO_D, qi * PAIR_IN(c, MJ) * rho_i * (dot_i * (d + k->rho0 * hp) - gi));
    PAIR_PUT_J(c, RHO_D, qj * PAIR_IN(c, MI) * rho_j * (dot_j * (k->rho0 * hm - d) + gj));
}

#endif
