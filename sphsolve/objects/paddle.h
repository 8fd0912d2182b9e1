/* A wavemaker paddle (file `wavemakers`, or the legacy's `wavemaker` with
 * its first paddle; SOLVER_SPEC.md §9.2). Its particles' x and u follow a
 * prescribed motion, evaluated at the start-of-step time after each step:
 *  1 piston: x = x_0 + A sin(2 pi t / T), or with several components the
 *    legacy's tanh blend of consecutive ones around their start times;
 *  2 piston-flap: x = x_c + z_f S/2 cos(2 pi t / T), z_f = 1 + (z - d)/(d + l)
 *    for still-water depth d and flap length l (a flap hinged below the bed);
 *  3 prescribed motion: x and u interpolated in a table of (t, x, u), the
 *    same x for every particle.
 * With repulsive boundaries the walls' normals follow the motion. */
#ifndef SPH_PADDLE_H
#define SPH_PADDLE_H

#include "../run.h"

void paddle_move(struct sph_run *run, struct sph_object *o);
void paddle_free(struct sph_object *o);
/* its components' index and its particles' start-up x */
struct sph_object_state paddle_state(struct sph_object *o);
/* the grid's left edge: a flap swings up to 1.5 strokes left of its centre */
sph_real paddle_grid_xmin(const struct sph_object *o, sph_real xmin);

#endif
