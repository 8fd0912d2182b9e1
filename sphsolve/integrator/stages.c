#include "stages.h"

#include "../boundary/mdbc.h"
#include "../cells.h"
#include "../diffusion/density_diffusion.h"
#include "../diffusion/density_gradient.h"
#include "../eos/eos.h"
#include "../interaction.h"
#include "../kernel_correction/kernel_correction_kc.h"
#include "../kernel_correction/kernel_correction_kgc.h"
#include "../parallel.h"
#include "../riemann/riemann.h"
#include "../timestep.h"
#include "../vorticity/vorticity.h"

enum sph_status stage_rates(struct sph_run *run, struct sph_err *err)
{
    if (run->rates_hook)
        return run->rates_hook(run, err);
    enum sph_status st = cells_refresh(run, err);
    if (st)
        return st;
    /* mDBC: the boundary densities from the fluid as it is now, and the
     * velocities the fluid sees at the wall for this sweep only */
    const int mdbc = SPH_OPT(run, mdbc) != MDBC_NONE;
    if (mdbc)
        mdbc_update(run);
    if (SPH_OPT(run, riemann) != RIEMANN_NONE) {
        st = riemann_forces(run, err);
    } else {
        if (run->p.kgc_l11)
            kernel_correction_kgc(run);
        if (run->par.dd_dsph)
            density_gradient(run);
        if (run->par.dd_walls)
            diffusion_inner(run);
        interaction_forces(run); /* with SPS the stresses for the next sweep too */
        if (run->p.kc_scale)
            kernel_correction_kc(run);
    }
    if (!st && run->ipoute && run->p.curl_a)
        vorticity_sweep(run);
    if (mdbc)
        mdbc_restore(run);
    return st;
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

enum sph_status stage_predict(struct sph_run *run, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n, nb = (size_t)run->par.nb, first = (size_t)run->par.nstart - 1;
    const sph_real dt = run->dt, dt2 = R(0.5) * dt;
    enum sph_status st = stage_rates(run, err);
    if (st)
        return st;
    /* Each fluid particle's updates depend on itself only, and the
     * boundary updates (boundary_stage) on boundary particles only: one
     * pass over the fluid, in the order of the legacy's separate loops,
     * then the equation of state over the same particles (the motion does
     * not read it), each pass vectorised. The time step from the rates
     * just found is taken in the same region, each thread from its
     * particles before it changes their sound speeds. */
    const int vdt = run->par.variable_dt;
    const size_t tfirst = timestep_first(run);
    struct timestep_max tmax = TIMESTEP_MAX_NONE;
#pragma omp parallel
    {
        struct timestep_max mine = TIMESTEP_MAX_NONE;
        size_t a, b;
        sph_share(&run->shares, first, nb, &a, &b);
        if (vdt)
            timestep_scan(run, a > tfirst ? a : tfirst, b, &mine);
        for (size_t i = a; i < b; i++)
            stage_save(p, i);
        const double t0 = stage_fluid_begin(run, nb, n, &a, &b);
        if (vdt) /* (the step's particles start at or after first: timestep_first) */
            timestep_scan(run, a, b, &mine);
#pragma omp simd
        for (size_t i = a; i < b; i++) {
            stage_save(p, i);
            p->rho[i] = stage_half_rho(p, i, dt, dt2);
            p->pvol[i] = p->m[i] / p->rho[i];
            p->te[i] = stage_half_te(p, i, dt, dt2);
            stage_half_motion(run, i, dt2);
        }
        stage_fluid_end(run, a, b, t0);
        if (vdt) {
#pragma omp critical
            timestep_merge(&tmax, &mine);
        }
    }
    if (vdt)
        run->ddt_p = timestep_finish(run, &tmax);
    boundary_stage(run, &stage_rule_predict, dt, dt2);
    return SPH_OK;
}
