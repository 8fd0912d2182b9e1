/* The sliding wedge (files `Tsunami_Landslide.txt` and its motion table
 * `Benchmark_4_run30.txt`; SOLVER_SPEC.md §9.3): every moving boundary
 * particle slides down the bed of slope s, following the table's travel
 * X(t) (interpolated linearly; the travel is towards -x):
 *   x = x_0 - X(t),  z = z_0 - (x_0 - x) s,
 * with the velocity the change of position over the step just taken. It
 * moves after each step; before the first record's time and after the
 * last it stays where it is (at rest after the last in the default build;
 * the legacy keeps the last velocity). */
#ifndef SPH_WEDGE_H
#define SPH_WEDGE_H

#include "../run.h"

void wedge_move(struct sph_run *run, struct sph_object *o);
void wedge_free(struct sph_object *o);
/* its particles' start-up positions */
struct sph_object_state wedge_state(struct sph_object *o);
static inline sph_real wedge_grid_xmin(const struct sph_object *o, sph_real xmin)
{
    (void)o;
    return xmin;
}

#endif
