#include "interaction.h"

#include "parallel.h"

#include "boundary/pair_dynamic.h"
#include "kernel/kernel.h"

/* one sweep per kernel: the kernel is chosen once per sweep, not per pair;
 * particle i's sums live in acc_ while its row of pairs runs */
#define SWEEP_I_BEGIN(run, ctx, i)                                                                \
    struct pair_acc acc_;                                                                         \
    pair_acc_load(&(run)->p, i, &acc_)
#define SWEEP_I_END(run, ctx, i) pair_acc_store(&(run)->p, i, &acc_)
/* each thread keeps its own maximum of v.r/(r^2 + eta^2) */
struct force_ctx {
    sph_real visc_dt;
};
#define SWEEP_CTX_TYPE struct force_ctx
#define SWEEP_CTX_INIT(run, c) ((c)->visc_dt = 0)
#define SWEEP_CTX_MERGE(run, ctx, c) ((ctx)->visc_dt = r_max((c)->visc_dt, (ctx)->visc_dt))
#define SWEEP_NAME sweep_forces_gaussian
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_gaussian(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                             \
        pair_dynamic(run, &(ctx)->visc_dt, &acc_, i, j, drx, drz, rr2, w_, fx_, fz_);             \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_quadratic
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_quadratic(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                            \
        pair_dynamic(run, &(ctx)->visc_dt, &acc_, i, j, drx, drz, rr2, w_, fx_, fz_);             \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_cubic
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_cubic(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                                \
        pair_dynamic(run, &(ctx)->visc_dt, &acc_, i, j, drx, drz, rr2, w_, fx_, fz_);             \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#define SWEEP_NAME sweep_forces_wendland
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)                                                 \
    do {                                                                                          \
        sph_real w_, fx_, fz_;                                                                    \
        kernel_wendland(&(run)->par, rr2, drx, drz, &w_, &fx_, &fz_);                             \
        pair_dynamic(run, &(ctx)->visc_dt, &acc_, i, j, drx, drz, rr2, w_, fx_, fz_);             \
    } while (0)
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_PAIR

#undef SWEEP_I_BEGIN
#undef SWEEP_I_END
#undef SWEEP_CTX_TYPE
#undef SWEEP_CTX_INIT
#undef SWEEP_CTX_MERGE

void interaction_forces(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const size_t n = p->n;
    /* floating-body particles (none yet), then every integrated particle */
    SPH_PARALLEL_FOR
    for (size_t i = (size_t)run->par.nstart - 1; i < n; i++) {
        p->pr[i] = p->p[i] / (p->rho[i] * p->rho[i]);
        p->ax[i] = p->az[i] = p->ar[i] = 0;
        p->ux[i] = p->wx[i] = 0;
        p->ate[i] = 0;
    }
    struct force_ctx ctx = {run->visc_dt};
    switch (SPH_OPT(run, kernel)) {
    case KERNEL_GAUSSIAN:
        sweep_forces_gaussian(run, &ctx);
        break;
    case KERNEL_QUADRATIC:
        sweep_forces_quadratic(run, &ctx);
        break;
    case KERNEL_CUBIC:
        sweep_forces_cubic(run, &ctx);
        break;
    default:
        sweep_forces_wendland(run, &ctx);
        break;
    }
    run->visc_dt = ctx.visc_dt;
}
