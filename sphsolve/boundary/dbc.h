/* The density update of dynamic boundary particles (Hughes & Graham 2009
 * correction, SOLVER_SPEC.md §2.9): boundary densities are integrated only
 * every ndt_DBCPerform steps, using that step's rates, and never fall below
 * rho0, so the boundary pressure is never negative. */
#ifndef SPH_DBC_H
#define SPH_DBC_H

#include "../run.h"

/* Called once per step in the predictor: decides whether this step
 * updates the boundaries (run->idbc) and applies the half-step update. */
void dbc_predict(struct sph_run *run, sph_real dt2);
/* The corrector's half step and its extrapolation, on update steps. */
void dbc_correct_half(struct sph_run *run, sph_real dt2);
void dbc_correct_final(struct sph_run *run);

#endif
