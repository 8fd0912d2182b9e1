#include "dbc.h"

#include "../eos/eos.h"
#include "../parallel.h"

void dbc_predict(struct sph_run *run, sph_real dt2)
{
    run->idbc = 0;
    if (SPH_OPT(run, boundary) != BOUNDARY_DYNAMIC)
        return;
    struct sph_particles *p = &run->p;
    const sph_real rho0 = run->par.rho0;
    run->nstep_dbc++;
    if (run->nstep_dbc % SPH_OPT(run, dbc_period) != 0)
        return;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < (size_t)run->par.nb; i++) {
        p->rho[i] = p->rhoo[i] + dt2 * p->ar[i];
        if (p->rho[i] < rho0)
            p->rho[i] = rho0;
        p->pvol[i] = p->m[i] / p->rho[i];
        p->te[i] = p->teo[i] + dt2 * p->ate[i];
        eos_particle(run, i);
    }
    run->idbc = 1;
    run->nstep_dbc = 0;
}

void dbc_correct_half(struct sph_run *run, sph_real dt2)
{
    if (!run->idbc)
        return;
    struct sph_particles *p = &run->p;
    const sph_real rho0 = run->par.rho0;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < (size_t)run->par.nb; i++) {
        p->rho[i] = p->rhoo[i] + dt2 * p->ar[i];
        if (p->rho[i] < rho0)
            p->rho[i] = rho0;
        p->te[i] = p->teo[i] + dt2 * p->ate[i];
    }
}

void dbc_correct_final(struct sph_run *run)
{
    if (!run->idbc)
        return;
    struct sph_particles *p = &run->p;
    const sph_real rho0 = run->par.rho0;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < (size_t)run->par.nb; i++) {
        p->rho[i] = R(2.0) * p->rho[i] - p->rhoo[i];
        if (p->rho[i] < rho0)
            p->rho[i] = rho0;
        p->pvol[i] = p->m[i] / p->rho[i];
        p->te[i] = R(2.0) * p->te[i] - p->teo[i];
        eos_particle(run, i);
    }
}
