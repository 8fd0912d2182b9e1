/* Density filters, applied every ndt_FilterPerform steps after the PART
 * output of the step (SOLVER_SPEC.md §6). They use the cell lists of the
 * last refresh of the step with the current positions, fluid pairs only. */
#ifndef SPH_FILTER_H
#define SPH_FILTER_H

#include "../run.h"

/* zeroth-order Shepard renormalisation: rho_i = sum m_j W_ij / sum V_j W_ij */
void filter_shepard(struct sph_run *run);
/* first-order moving-least-squares (Colagrossi & Landrino 2003) */
void filter_mls(struct sph_run *run);

static inline void filter_apply(struct sph_run *run)
{
    switch (SPH_OPT(run, density_filter)) {
    case FILTER_SHEPARD:
        filter_shepard(run);
        break;
    case FILTER_MLS:
        filter_mls(run);
        break;
    default:
        break;
    }
}

#endif
