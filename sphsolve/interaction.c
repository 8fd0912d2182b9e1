#include "interaction.h"

#include "boundary/pair_dynamic.h"
#include "kernel/kernel.h"

/* one sweep per kernel: the kernel is chosen once per sweep, not per pair */
#define SWEEP_NAME sweep_forces_gaussian
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_gaussian(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                             \
        pair_dynamic(run, i, j, drx, drz, rr2, w_, fx_, fz_);                                     \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_quadratic
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_quadratic(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                            \
        pair_dynamic(run, i, j, drx, drz, rr2, w_, fx_, fz_);                                     \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_cubic
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_cubic(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                                \
        pair_dynamic(run, i, j, drx, drz, rr2, w_, fx_, fz_);                                     \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_wendland
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_wendland(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                             \
        pair_dynamic(run, i, j, drx, drz, rr2, w_, fx_, fz_);                                     \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

void interaction_forces(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n;
    /* floating-body particles (none yet), then every integrated particle */
    for (size_t i = (size_t)run->par.nstart - 1; i < n; i++) {
        p->pr[i] = p->p[i] / (p->rho[i] * p->rho[i]);
        p->ax[i] = p->az[i] = p->ar[i] = 0;
        p->ux[i] = p->wx[i] = 0;
        p->ate[i] = 0;
    }
    switch (SPH_OPT(run, kernel)) {
    case KERNEL_GAUSSIAN:
        sweep_forces_gaussian(run, NULL);
        break;
    case KERNEL_QUADRATIC:
        sweep_forces_quadratic(run, NULL);
        break;
    case KERNEL_CUBIC:
        sweep_forces_cubic(run, NULL);
        break;
    default:
        sweep_forces_wendland(run, NULL);
        break;
    }
    const sph_real eps = run->par.eps;
    for (size_t i = (size_t)run->par.nstart - 1; i < n; i++) {
        p->udot[i] = p->ax[i];
        p->wdot[i] = p->az[i];
        p->rdot[i] = p->ar[i];
        p->xcor[i] = eps * p->ux[i];
        p->zcor[i] = eps * p->wx[i];
        p->tedot[i] = p->ate[i];
    }
}

void interaction_correct(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const sph_real grx = run->par.grx, grz = run->par.grz;
    for (size_t i = (size_t)run->par.nb; i < p->n; i++) {
        p->udot[i] = p->udot[i] + grx * (sph_real)p->flag[i];
        p->wdot[i] = p->wdot[i] + grz * (sph_real)p->flag[i];
    }
    for (size_t i = (size_t)run->par.nb; i < p->n; i++) {
        p->xdot[i] = p->u[i] + p->xcor[i];
        p->zdot[i] = p->w[i] + p->zcor[i];
    }
}
