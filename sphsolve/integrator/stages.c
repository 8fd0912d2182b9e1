#include "stages.h"

#include "../cells.h"
#include "../interaction.h"

enum sph_status stage_rates(struct sph_run *run, struct sph_err *err)
{
    if (run->rates_hook)
        return run->rates_hook(run, err);
    enum sph_status st = cells_refresh(run, err);
    if (st)
        return st;
    interaction_forces(run);
    return SPH_OK;
}

sph_real stage_half_rho(const struct sph_particles *p, size_t i, sph_real dt, sph_real dt2)
{
    (void)dt;
    return p->rhoo[i] + dt2 * p->ar[i];
}

sph_real stage_half_te(const struct sph_particles *p, size_t i, sph_real dt, sph_real dt2)
{
    (void)dt;
    return p->teo[i] + dt2 * p->ate[i];
}

const struct boundary_stage_rule stage_rule_predict = {1, 1, stage_half_rho, stage_half_te};
