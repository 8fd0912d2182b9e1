#include "interaction.h"

#include "parallel.h"

#include "boundary/pair_dynamic.h"
#include "boundary/pair_dynamic_search.h"
#include "pair_batch.h"
#include "kernel/kernel.h"

/* One sweep per kernel, batched (pair_batch.h): the kernel is chosen once
 * per sweep, not per pair. Each thread has its own batch and its own
 * maximum of v.r/(r^2 + eta^2). */
struct force_ctx {
    sph_real visc_dt;
    struct pair_batch batch;
};

/* pass 2: the sums, pair after pair; particle i's sums stay in acc while
 * its consecutive pairs run */
static void force_batch_apply(struct sph_run *run, const struct pair_batch *b)
{
    struct sph_particles *p = &run->p;
    int cur = b->i[0];
    struct pair_acc acc;
    pair_acc_load(p, cur, &acc);
    for (int q = 0; q < b->n; q++) {
        const int i = b->i[q];
        if (i != cur) {
            pair_acc_store(p, cur, &acc);
            cur = i;
            pair_acc_load(p, cur, &acc);
        }
        pair_dynamic_add_i(&acc, &b->ti[0][q], SPH_BATCH_LD);
        pair_dynamic_add_j(p, b->j[q], &b->tj[0][q], SPH_BATCH_LD);
    }
    pair_acc_store(p, cur, &acc);
}

/* pass 1 for kernel KFN: gather (1a; done by the search where it can:
 * pair_dynamic_search.h), then the vectorised arithmetic (1b); TENSILE is
 * a constant in each copy */
#define FORCE_PASS1(KFN, TENSILE)                                                                 \
    do {                                                                                          \
        if (!SPH_PAIR_DYNAMIC_SEARCH) {                                                           \
            const sph_pos *x = run->p.x, *z = run->p.z;                                           \
            for (int q = 0; q < n; q++) {                                                         \
                const int i = b->i[q], j = b->j[q];                                               \
                b->drx[q] = x[i] - x[j];                                                          \
                b->drz[q] = z[i] - z[j];                                                          \
                pair_dynamic_gather(&run->p, TENSILE, i, j, &b->in[0][q], SPH_BATCH_LD);         \
            }                                                                                     \
        }                                                                                         \
        const struct sph_params *k_ = &run->par;                                                  \
        _Pragma("omp simd reduction(max : vdt)") for (int q = 0; q < n; q++)                      \
        {                                                                                         \
            const sph_pos drx = b->drx[q], drz = b->drz[q];                                       \
            const sph_real rr2 = (sph_real)(drx * drx + drz * drz);                               \
            sph_real w, fx, fz;                                                                   \
            KFN(k_, rr2, drx, drz, &w, &fx, &fz);                                                 \
            const sph_real c = pair_dynamic_terms(k_, TENSILE, drx, drz, rr2, w, fx, fz,          \
                                                  &b->in[0][q], &b->ti[0][q], &b->tj[0][q],       \
                                                  SPH_BATCH_LD);                                  \
            vdt = r_max(c, vdt);                                                                  \
        }                                                                                         \
    } while (0)

#define FORCE_BATCH(name, KFN)                                                                    \
    static void name(struct sph_run *run, struct force_ctx *ctx, struct pair_batch *b)            \
    {                                                                                             \
        const int n = b->n;                                                                       \
        sph_real vdt = ctx->visc_dt;                                                              \
        if (run->par.tensile)                                                                     \
            FORCE_PASS1(KFN, 1);                                                                  \
        else                                                                                      \
            FORCE_PASS1(KFN, 0);                                                                  \
        ctx->visc_dt = vdt;                                                                       \
        force_batch_apply(run, b);                                                                \
        b->n = 0;                                                                                 \
    }

_Static_assert(PAIR_TERMS == SPH_BATCH_TERMS && PAIR_INPUTS == SPH_BATCH_INPUTS,
               "pair_batch.h holds every pair input and term");

#define SWEEP_CTX_TYPE struct force_ctx
#define SWEEP_CTX_INIT(run, c) ((c)->visc_dt = 0, (c)->batch.n = 0)
#define SWEEP_CTX_MERGE(run, ctx, c) ((ctx)->visc_dt = r_max((c)->visc_dt, (ctx)->visc_dt))
#define SWEEP_BATCH_OF(ctx) (&(ctx)->batch)
#if SPH_PAIR_DYNAMIC_SEARCH
#define SWEEP_SEARCH_RANGE(run, b, k2, j0, j1, i, xi, zi)                                         \
    pair_dynamic_search(run, k2, j0, j1, i, xi, zi, (run)->par.tensile, b)
#endif

FORCE_BATCH(batch_forces_gaussian, kernel_gaussian)
#define SWEEP_NAME sweep_forces_gaussian
#define SWEEP_BATCH batch_forces_gaussian
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_BATCH

FORCE_BATCH(batch_forces_quadratic, kernel_quadratic)
#define SWEEP_NAME sweep_forces_quadratic
#define SWEEP_BATCH batch_forces_quadratic
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_BATCH

FORCE_BATCH(batch_forces_cubic, kernel_cubic)
#define SWEEP_NAME sweep_forces_cubic
#define SWEEP_BATCH batch_forces_cubic
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_BATCH

FORCE_BATCH(batch_forces_wendland, kernel_wendland)
#define SWEEP_NAME sweep_forces_wendland
#define SWEEP_BATCH batch_forces_wendland
#include "sweep.h"
#undef SWEEP_NAME
#undef SWEEP_BATCH

#undef SWEEP_CTX_TYPE
#undef SWEEP_CTX_INIT
#undef SWEEP_CTX_MERGE
#undef SWEEP_BATCH_OF
#undef SWEEP_SEARCH_RANGE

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
#if SPH_PAIR_DYNAMIC_SEARCH
    /* the fields the search reads, in list order */
    const struct sph_cells *c = &run->cells;
    const int tensile = run->par.tensile;
    for (int kind = KIND_BOUNDARY; kind <= KIND_FLUID; kind++) {
        const int *list = c->list[kind];
        sph_real *const *v = c->view[kind];
        SPH_PARALLEL_FOR
        for (int e = 0; e < c->start[kind][c->nct]; e++) {
            const int j = list[e];
            v[VIEW_U][e] = p->u[j];
            v[VIEW_W][e] = p->w[j];
            v[VIEW_RHO][e] = p->rho[j];
            v[VIEW_CS][e] = p->cs[j];
            v[VIEW_PR][e] = p->pr[j];
            v[VIEW_M][e] = p->m[j];
            if (tensile)
                v[VIEW_TR][e] = tensile_r(p, j);
        }
    }
#endif
    struct force_ctx ctx;
    ctx.visc_dt = run->visc_dt;
    ctx.batch.n = 0;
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

int interaction_view_fields(const struct sph_run *run)
{
    if (!SPH_PAIR_DYNAMIC_SEARCH)
        return 0;
    return run->par.tensile ? VIEW_FIELDS : VIEW_TR;
}
