/* The Riemann formulations' force sweep (riemann_sweep.c): the rates of a
 * stage where iRiemannSolver > 0, in place of interaction_forces. */
#ifndef SPH_RIEMANN_H
#define SPH_RIEMANN_H

#include "../run.h"

/* The rates of every particle from the current state, and the maximum
 * of v.r/(r^2 + eta^2) into run->visc_dt; SPH_EFAIL where the Riemann
 * solver finds no state for a pair (a diverged run). */
enum sph_status riemann_forces(struct sph_run *run, struct sph_err *err);

#endif
