/* Time integrators: one step advances the run by its dt and leaves in
 * run->dt the dt of the next step. Only the predictor-corrector
 * (SOLVER_SPEC.md §2.4) is implemented. */
#ifndef SPH_INTEGRATOR_H
#define SPH_INTEGRATOR_H

#include "../parallel.h"
#include "../run.h"

enum sph_status predictor_corrector_step(struct sph_run *run, struct sph_err *err);

static inline enum sph_status integrator_step(struct sph_run *run, struct sph_err *err)
{
    return predictor_corrector_step(run, err);
}

/* y = y0 + h f for n values: the elementary stage update every integrator
 * is made of. */
static inline void stage_update(size_t n, sph_real *y, const sph_real *y0, const sph_real *f,
                                sph_real h)
{
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < n; i++)
        y[i] = y0[i] + h * f[i];
}

#endif
