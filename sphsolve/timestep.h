/* Variable time step (Monaghan 1989; SOLVER_SPEC.md §3.1):
 *   dt1 = sqrt(h / |a|) for the particle with the largest SPH acceleration
 *   (chosen without gravity, evaluated with it),
 *   dt2 = h / (c_max + h max_ij v.r/(r^2 + eta^2)),
 *   dt_new = CFL min(dt1, dt2). */
#ifndef SPH_TIMESTEP_H
#define SPH_TIMESTEP_H

#include "run.h"

/* Sets run->dtinfo and returns dt_new. */
sph_real timestep_variable(struct sph_run *run);

#endif
