/* The conservative formulation's steps (iRiemannSolver = 1; SOLVER_SPEC.md
 * §2.8): the state integrated is each particle's volume V, mass V rho,
 * momentum V rho u and total energy V E; density, velocity and thermal
 * energy follow from them (rho = V rho / V, u = V rho u / V rho,
 * e = E/rho - |u|^2/2). The predictor-corrector and the symplectic
 * schemes share the predictor (a half step with the rates at t) and
 * differ in the corrector:
 *  - predictor-corrector: the half step again from the rates at t + dt/2,
 *    then y = 2 y_half - y_0;
 *  - symplectic: V and V rho by the exact solutions of their linear rate
 *    equations over the step (V_0 (2 + e dt)/(2 - e dt), e = V'/V), the
 *    momentum by a whole step, positions by the mean velocity, and the
 *    energy on from its half-step value (the legacy's).
 * Floating bodies move after each stage by half the step (objects/body.h).
 * Only repulsive boundaries run this formulation: the boundary particles
 * are not integrated. */
#include "integrator.h"

#include "../eos/eos.h"
#include "../objects/body.h"
#include "../objects/objects.h"
#include "../parallel.h"
#include "../timestep.h"
#include "rates.h"
#include "stages.h"

/* the derived state of fluid particle i from its conserved state; rho
 * already set */
static inline void conservative_derive_velocity(struct sph_particles *p, size_t i)
{
    p->u[i] = p->vrhou[i] / p->vrho[i];
    p->w[i] = p->vrhow[i] / p->vrho[i];
}

static inline void conservative_derive_energy(struct sph_particles *p, size_t i)
{
    p->etot[i] = p->vte[i] / p->pvol[i];
    p->te[i] = (p->etot[i] / p->rho[i]) - R(0.5) * (p->u[i] * p->u[i] + p->w[i] * p->w[i]);
}

/* the floating bodies' half step, from the forces of the stage just swept
 * (never in a run's first step, as the legacy) */
static enum sph_status conservative_bodies(struct sph_run *run, sph_real dt2, struct sph_err *err)
{
    return bodies_stage(run, dt2, err);
}

/* The rates at t, the predictor's time step, the state saved and the half
 * step with dt2 = dt/2, then the bodies' half step. */
static enum sph_status conservative_predict(struct sph_run *run, sph_real dt2, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n, nb = (size_t)run->par.nb;
    enum sph_status st = stage_rates(run, err);
    if (st)
        return st;
    if (run->par.variable_dt)
        run->ddt_p = timestep_conservative(run);
#pragma omp parallel
    {
        size_t a, b;
        const double t0 = stage_fluid_begin(run, nb, n, &a, &b);
        for (size_t i = a; i < b; i++) {
            stage_save(p, i);
            p->vol_o[i] = p->pvol[i];
            p->vrho_o[i] = p->vrho[i];
            p->vrhou_o[i] = p->vrhou[i];
            p->vrhow_o[i] = p->vrhow[i];
            p->vte_o[i] = p->vte[i];
            p->pvol[i] = p->vol_o[i] + dt2 * p->avol[i];
            p->vrho[i] = p->vrho_o[i] + dt2 * p->ar[i];
            p->rho[i] = p->vrho[i] / p->pvol[i];
            p->x[i] = p->xo[i] + dt2 * rate_x(run, i);
            p->z[i] = p->zo[i] + dt2 * rate_z(run, i);
            p->vrhou[i] = p->vrhou_o[i] + dt2 * p->ax[i];
            p->vrhow[i] = p->vrhow_o[i] + dt2 * p->az[i];
            conservative_derive_velocity(p, i);
            p->vte[i] = p->vte_o[i] + dt2 * p->ate[i];
            conservative_derive_energy(p, i);
        }
        stage_fluid_end(run, a, b, t0);
    }
    return conservative_bodies(run, dt2, err);
}

static enum sph_status conservative_symplectic(struct sph_run *run, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n, nb = (size_t)run->par.nb;
    const sph_real dt = run->dt, dt2 = R(0.5) * dt;
    enum sph_status st;
    if ((st = conservative_predict(run, dt2, err)) || (st = stage_rates(run, err)))
        return st;
#pragma omp parallel
    {
        size_t a, b;
        const double t0 = stage_fluid_begin(run, nb, n, &a, &b);
        for (size_t i = a; i < b; i++) {
            const sph_real e_v = p->avol[i] / p->pvol[i];
            p->pvol[i] = p->vol_o[i] * (R(2.0) + e_v * dt) / (R(2.0) - e_v * dt);
            p->vrho[i] = p->vrho_o[i] * (R(2.0) * p->vrho[i] + p->ar[i] * dt) /
                         (R(2.0) * p->vrho[i] - p->ar[i] * dt);
            p->rho[i] = p->vrho[i] / p->pvol[i];
            p->vrhou[i] = p->vrhou_o[i] + dt * p->ax[i];
            p->vrhow[i] = p->vrhow_o[i] + dt * p->az[i];
            conservative_derive_velocity(p, i);
            p->x[i] = p->xo[i] + dt2 * (p->uo[i] + p->u[i]);
            p->z[i] = p->zo[i] + dt2 * (p->wo[i] + p->w[i]);
            p->vte[i] = p->vte[i] + dt2 * p->ate[i]; /* from the half step's, as the legacy */
            conservative_derive_energy(p, i);
        }
        stage_fluid_end(run, a, b, t0);
    }
    objects_move(run); /* the prescribed motions, with this step's dt */
    if ((st = conservative_bodies(run, dt2, err)))
        return st;
    if (run->par.variable_dt) {
        run->ddt_c = timestep_conservative(run);
        run->dt = r_min(run->ddt_p, run->ddt_c);
    }
    return SPH_OK;
}

static enum sph_status conservative_predictor_corrector(struct sph_run *run, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n, nb = (size_t)run->par.nb;
    const sph_real dt2 = R(0.5) * run->dt;
    enum sph_status st;
    if ((st = conservative_predict(run, dt2, err)) || (st = stage_rates(run, err)))
        return st;
    if (run->par.variable_dt) {
        run->ddt_c = timestep_conservative(run);
        run->dt = r_min(run->ddt_p, run->ddt_c);
    }
#pragma omp parallel
    {
        size_t a, b;
        const double t0 = stage_fluid_begin(run, nb, n, &a, &b);
        for (size_t i = a; i < b; i++) {
            p->pvol[i] = p->vol_o[i] + dt2 * p->avol[i];
            p->vrho[i] = p->vrho_o[i] + dt2 * p->ar[i];
            p->vte[i] = p->vte_o[i] + dt2 * p->ate[i];
            p->x[i] = p->xo[i] + dt2 * rate_x(run, i);
            p->z[i] = p->zo[i] + dt2 * rate_z(run, i);
            p->vrhou[i] = p->vrhou_o[i] + dt2 * p->ax[i];
            p->vrhow[i] = p->vrhow_o[i] + dt2 * p->az[i];
            p->pvol[i] = R(2.) * p->pvol[i] - p->vol_o[i];
            p->vrho[i] = R(2.) * p->vrho[i] - p->vrho_o[i];
            p->rho[i] = p->vrho[i] / p->pvol[i];
            p->x[i] = R(2.) * p->x[i] - p->xo[i];
            p->z[i] = R(2.) * p->z[i] - p->zo[i];
            p->vrhou[i] = R(2.) * p->vrhou[i] - p->vrhou_o[i];
            p->vrhow[i] = R(2.) * p->vrhow[i] - p->vrhow_o[i];
            conservative_derive_velocity(p, i);
            p->vte[i] = R(2.) * p->vte[i] - p->vte_o[i];
            conservative_derive_energy(p, i);
        }
        stage_fluid_end(run, a, b, t0);
    }
    objects_move(run);
    return conservative_bodies(run, dt2, err);
}

enum sph_status conservative_step(struct sph_run *run, struct sph_err *err)
{
    if (SPH_OPT(run, integrator) == INTEGRATOR_SYMPLECTIC)
        return conservative_symplectic(run, err);
    return conservative_predictor_corrector(run, err);
}

void conservative_init(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    for (size_t i = 0; i < p->n; i++) {
        p->vrho[i] = p->m[i];
        p->vrhou[i] = p->pvol[i] * p->rho[i] * p->u[i];
        p->vrhow[i] = p->pvol[i] * p->rho[i] * p->w[i];
        p->etot[i] = p->rho[i] * (p->te[i] + R(0.5) * (p->u[i] * p->u[i] + p->w[i] * p->w[i]));
        p->vte[i] = p->pvol[i] * p->etot[i];
    }
}
