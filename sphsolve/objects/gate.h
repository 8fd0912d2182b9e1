/* A moving gate (file `gate`, SOLVER_SPEC.md §9.1): from t_start on, its
 * particles move with the gate velocity, vertically no higher than the top
 * of the initial grid. It moves after each step, with the new dt. */
#ifndef SPH_GATE_H
#define SPH_GATE_H

#include "../run.h"

void gate_move(struct sph_run *run, struct sph_object *o);
static inline void gate_free(struct sph_object *o) { (void)o; }
static inline struct sph_object_state gate_state(struct sph_object *o)
{
    (void)o;
    return (struct sph_object_state){0};
}
static inline sph_real gate_grid_xmin(const struct sph_object *o, sph_real xmin)
{
    (void)o;
    return xmin;
}

#endif
