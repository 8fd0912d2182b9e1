/* The walls of repulsive boundaries (SOLVER_SPEC.md §9.5): for each
 * boundary particle its neighbours along the wall (from NORMALS.init), and
 * from their positions the unit normal, the tangent and the distances to
 * both neighbours, recomputed whenever boundary particles move. */
#ifndef SPH_NORMALS_H
#define SPH_NORMALS_H

#include "../run.h"

/* Allocates the walls of the run's nb boundary particles; prev and next
 * are 0-based neighbour indices (a particle that is its own neighbour ends
 * its wall). */
enum sph_status normals_init(struct sph_run *run, const int *prev, const int *next,
                             struct sph_err *err);
void normals_free(struct sph_run *run);
/* The walls are kept in case order (wall k is boundary particle k + 1,
 * wherever the storage order puts it: p->slot[k]).
 * Recomputes the walls of boundary particles first..last - 1 (0-based)
 * from the current positions: n = (-d_z, d_x)/|d| with d the sum of the
 * spacings to both neighbours (a missing neighbour mirrored), t = (n_z,
 * -n_x), and the two spacings (h/1000 where one is 0). */
void normals_update(struct sph_run *run, size_t first, size_t last);

#endif
