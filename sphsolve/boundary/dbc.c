/* The density update of dynamic boundary particles (Hughes & Graham 2009
 * correction, SOLVER_SPEC.md §2.9): boundary densities are integrated only
 * every ndt_DBCPerform steps, by the integrator's own stage rule, using
 * that step's rates, and never fall below rho0, so the boundary pressure
 * is never negative. */
#include "boundary.h"

#include "../eos/eos.h"
#include "../parallel.h"

void dbc_stage(struct sph_run *run, const struct boundary_stage_rule *rule, sph_real dt,
               sph_real dt2)
{
    if (rule->first) {
        run->idbc = 0;
        run->nstep_dbc++;
        if (run->nstep_dbc % SPH_OPT(run, dbc_period) != 0)
            return;
        run->idbc = 1;
        run->nstep_dbc = 0;
    } else if (!run->idbc) {
        return;
    }
    struct sph_particles *p = &run->p;
    const sph_real rho0 = run->par.rho0;
    const int state = rule->state;
    /* each thread its share of the boundary (shares.h) */
#pragma omp parallel
    {
        size_t a, b;
        sph_share(&run->shares, 0, (size_t)run->par.nb, &a, &b);
        for (size_t i = a; i < b; i++) {
            p->rho[i] = rule->rho(p, i, dt, dt2);
            if (p->rho[i] < rho0)
                p->rho[i] = rho0;
            if (state)
                p->pvol[i] = p->m[i] / p->rho[i];
            p->te[i] = rule->te(p, i, dt, dt2);
            if (state)
                eos_particle(run, i);
        }
    }
}
