/* Time integrators: one step advances the run by its dt and leaves in
 * run->dt the dt of the next step. One file per member of
 * SPH_INTEGRATOR_LIST (sph_axes.h) that the solver implements, each
 * defining <name>_step; they share stages.h and call the boundary and
 * object hooks, so none knows a boundary treatment or an object kind. */
#ifndef SPH_INTEGRATOR_H
#define SPH_INTEGRATOR_H

#include "../parallel.h"
#include "../run.h"

#define SPH_INTEGRATOR_DECLARE(NAME, name)                                                        \
    enum sph_status name##_step(struct sph_run *run, struct sph_err *err);
SPH_INTEGRATOR_LIST(SPH_OPTION_EACH, SPH_INTEGRATOR_DECLARE)
#undef SPH_INTEGRATOR_DECLARE

/* the conservative formulation's predictor-corrector and symplectic steps
 * (conservative.c), and its state formed from the loaded particles */
enum sph_status conservative_step(struct sph_run *run, struct sph_err *err);
void conservative_init(struct sph_run *run);

static inline enum sph_status integrator_step(struct sph_run *run, struct sph_err *err)
{
    if (SPH_OPT(run, riemann) == RIEMANN_CONSERVATIVE)
        return conservative_step(run, err);
#define SPH_INTEGRATOR_CALL(NAME, name) return name##_step(run, err);
    switch (SPH_OPT(run, integrator)) {
        SPH_INTEGRATOR_LIST(SPH_OPTION_CASE, SPH_INTEGRATOR_CALL)
    }
#undef SPH_INTEGRATOR_CALL
    return sph_fail(err, SPH_EFAIL, "integrator %d is not implemented", SPH_OPT(run, integrator));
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
