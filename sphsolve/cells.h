/* The cell grid of side 2h and its per-cell particle lists
 * (SOLVER_SPEC.md §1.4, §4.1). */
#ifndef SPH_CELLS_H
#define SPH_CELLS_H

#include "run.h"

/* Domain limits and the initial grid, from the particle extents; then
 * cells_setup. */
enum sph_status cells_init(struct sph_run *run, struct sph_err *err);
/* The lists for the grid already in run (a resumed run restores it):
 * buffers, the fixed boundaries binned (and, in the default build, stored
 * in cell order). */
enum sph_status cells_setup(struct sph_run *run, struct sph_err *err);
/* The "N()" block of every integrator stage: remove or wrap particles
 * that left the domain, adjust the grid height, and rebuild the lists. */
enum sph_status cells_refresh(struct sph_run *run, struct sph_err *err);
/* The default build stores fluid particles sorted by cell; this restores
 * that order (call between steps, after a refresh). The legacy-exact build
 * keeps the case order and this does nothing. */
void cells_sort_fluid(struct sph_run *run);
void cells_free(struct sph_cells *c);
/* Before a sweep of the default build: every row not yet claimed by a
 * thread nor swept (row_claim, row_done: sweep.h). */
void cells_sweep_begin(struct sph_cells *c);

/* check_limits: particles outside the container are parked at
 * (xtrash, ztrash) with flag 0; the grid follows the fluid upward. Returns
 * -1 when that grid would pass its cell-count limit (a particle flung
 * absurdly high). */
int limits_check(struct sph_run *run);

#endif
