/* The force sweep of one pair body: the template every boundary treatment
 * shares. Include it once per body after defining
 *   FORCE_BODY     the body's name (dynamic, ...): defines force_sweep_<name>
 *   FORCE_INPUTS   its input list: X(arg, INPUT, VIEW, how, when) (pair_terms.h)
 *   FORCE_TERMS    its terms: sph_real FORCE_TERMS(k, tensile, viscosity, diffusion,
 *                  g, c), returning the pair's v.r/(r^2 + eta^2) for the time
 *                  step (diffusion: 1 with density diffusion)
 * and optionally
 *   FORCE_WALLS    void FORCE_WALLS(run, b): rewrites the terms of some pairs
 *                  of the batch after the vectorised pass (a part of the body
 *                  that is not worth vectorising: the repulsive walls)
 *   FORCE_WALL_TERMS  sph_real FORCE_WALL_TERMS(run, b, vdt): the terms of a
 *                  batch of pairs of a boundary and a fluid particle only,
 *                  which the body treats apart (the repulsive walls): the
 *                  x and z accelerations of each pair's fluid particle into
 *                  rows 0 and 1 of ti (its only terms), given grad W as
 *                  the fluid particle sees it in frx, frz; returns the
 *                  running maximum of v.r/(r^2 + eta^2). The default
 *                  build's strips then put those pairs in a batch of their
 *                  own, and search them for fewer inputs:
 *   FORCE_WALL_INPUT(in) (with it) 1 for the inputs (IN_*) its pairs read
 *   FORCE_BOUNDARY_PAIRS(run) an expression: where true, the pairs of two
 *                  boundary particles too (sweep.h: SWEEP_BOUNDARY_PAIRS)
 *   FORCE_BEFORE(run), FORCE_AFTER(run): the includer's passes before and
 *                  after the pairs, each thread on its part, in the sweep's
 *                  region (sweep.h: SWEEP_BEFORE, SWEEP_AFTER); the views'
 *                  copies (below) follow FORCE_BEFORE there
 *
 * What it makes, in the order a batch runs (pair_batch.h):
 *  - the gather: on AVX-512 builds the search gathers the accepted pairs'
 *    inputs as it tests the candidates, from copies of the fields in cell
 *    list order (sph_cells.view); elsewhere a scalar gather after the
 *    search (pair_search.h). Both are made from the input list, with the
 *    same operations, so they gather the same values;
 *  - the terms pass: the kernel (kernel/) and the body's terms in one
 *    vectorised loop, instantiated per (kernel, viscosity, tensile) and
 *    chosen per batch, so no option is tested inside the pair loop;
 *  - the accumulation, pair after pair in the order found (pair_terms.h);
 *  - the sweep (sweep.h) around them, compiled once per body. */
#include "../parallel.h"
#include "../pair_search.h"
#include "../kernel/kernel.h"
#include "../kernel_correction/kernel_correction_kgc.h"
#include "pair_records.h"
#include "pair_terms.h"

#define FORCE_CAT2(a, b) a##b
#define FORCE_CAT(a, b) FORCE_CAT2(a, b)
#define FORCE_FN(what) FORCE_CAT(FORCE_CAT(force_, what), FORCE_CAT(_, FORCE_BODY))

#if SPH_SEARCH_AVX512 && !SPH_LEGACY_EXACT
#define FORCE_GATHERING_SEARCH 1
#else
#define FORCE_GATHERING_SEARCH 0
#endif
/* the wall pairs' batch: the strips' (legacy-exact builds keep every pair
 * in the sweep's order, in one batch) */
#if defined(FORCE_WALL_TERMS) && !SPH_LEGACY_EXACT
#define FORCE_WALL_BATCH 1
#else
#define FORCE_WALL_BATCH 0
#endif
#ifndef FORCE_WALL_INPUT
#define FORCE_WALL_INPUT_NONE
#define FORCE_WALL_INPUT(in) 1
#endif

/* an input formed with f_j needs the field in list order */
#define FORCE_NEEDS_VIEW_SUB 1
#define FORCE_NEEDS_VIEW_ADD 1
#define FORCE_NEEDS_VIEW_J 1
#define FORCE_NEEDS_VIEW_I 0

/* The fields the gathering search reads, in list order: for a list in
 * storage order the particle arrays themselves, for the rest (and every
 * field of a list out of order) copies. views_plan points the cell lists'
 * views at them; views_copy makes the copies where any are due, called
 * inside a parallel region (each kind's list in the threads' shares:
 * shares.h), after the fields are final. */
static int FORCE_FN(views_copies)(const struct sph_run *run, int kind)
{
    const struct sph_particles *p = &run->p;
    const struct sph_cells *c = &run->cells;
    PAIR_WHEN_DECLARE(run);
    int copies = 0;
#define FORCE_VIEW_NEEDS_COPY(a, name, vw, how, when)                                           \
    copies |= FORCE_NEEDS_VIEW_##how && (when) && !(c->in_order[kind] && VIEW_ARRAY_##vw(p));
    FORCE_INPUTS(FORCE_VIEW_NEEDS_COPY, _)
#undef FORCE_VIEW_NEEDS_COPY
    (void)p;
    (void)c;
    (void)kind;
    return FORCE_GATHERING_SEARCH && copies;
}

static void FORCE_FN(views_plan)(struct sph_run *run)
{
#if FORCE_GATHERING_SEARCH
    const struct sph_particles *p = &run->p;
    struct sph_cells *c = &run->cells;
    PAIR_WHEN_DECLARE(run);
    for (int kind = KIND_BOUNDARY; kind <= KIND_FLUID; kind++) {
        const int first = kind == KIND_BOUNDARY ? 0 : run->par.nb;
        for (int f = 0; f < VIEW_FIELDS; f++)
            c->view[kind][f] = f < c->nview ? interaction_view_storage(run, kind, f) : NULL;
#define FORCE_VIEW_ALIAS(a, name, vw, how, when)                                                \
    if (FORCE_NEEDS_VIEW_##how && (when) && c->in_order[kind] && VIEW_ARRAY_##vw(p))            \
        c->view[kind][VIEW_##vw] = pair_view_at(VIEW_ARRAY_##vw(p), first);
        FORCE_INPUTS(FORCE_VIEW_ALIAS, _)
#undef FORCE_VIEW_ALIAS
    }
#else
    (void)run;
#endif
}

static void FORCE_FN(views_copy)(struct sph_run *run)
{
#if FORCE_GATHERING_SEARCH
    const struct sph_particles *p = &run->p;
    struct sph_cells *c = &run->cells;
    PAIR_WHEN_DECLARE(run);
    for (int kind = KIND_BOUNDARY; kind <= KIND_FLUID; kind++) {
        if (!FORCE_FN(views_copies)(run, kind))
            continue;
        const int *list = c->list[kind];
        sph_real *v[VIEW_FIELDS];
        for (int f = 0; f < VIEW_FIELDS; f++)
            v[f] = f < c->nview ? interaction_view_storage(run, kind, f) : NULL;
        const int aliased = c->in_order[kind];
        size_t e0, e1;
        sph_share(&run->shares, 0, (size_t)c->start[kind][c->nct], &e0, &e1);
        for (int e = (int)e0; e < (int)e1; e++) {
            const int j = list[e];
            (void)j;
#define FORCE_VIEW_COPY(a, name, view, how, when)                                                 \
    if (FORCE_NEEDS_VIEW_##how && (when) && !(aliased && VIEW_ARRAY_##view(p)))                   \
        v[VIEW_##view][e] = VIEW_VALUE_##view(p, j);
            FORCE_INPUTS(FORCE_VIEW_COPY, _)
#undef FORCE_VIEW_COPY
        }
    }
#else
    (void)run;
#endif
}

/* how many VIEW fields (the first n) the cell lists must keep */
static int FORCE_FN(nviews)(const struct sph_run *run)
{
    PAIR_WHEN_DECLARE(run);
    int n = 0;
#define FORCE_VIEW_COUNT(a, name, view, how, when)                                                \
    if (FORCE_NEEDS_VIEW_##how && (when) && n < VIEW_##view + 1)                                  \
        n = VIEW_##view + 1;
    FORCE_INPUTS(FORCE_VIEW_COUNT, _)
#undef FORCE_VIEW_COUNT
    return FORCE_GATHERING_SEARCH ? n : 0;
}

#if FORCE_GATHERING_SEARCH
/* The candidate test of pair_search.h, eight candidates at a time, that
 * also forms the accepted pairs' separations and inputs (with the
 * operations of the scalar gather) and compresses them into the batch:
 * the candidates' fields are read as consecutive memory once, instead of
 * pair by pair. Appends the pairs of i with entries [j0, j1) of the
 * kind-k2 lists to b (room for j1 - j0 + SPH_SEARCH_SLACK entries);
 * returns their number. One copy per set of term groups, so that the
 * inputs of groups a run lacks cost no test in the loop, and one for the
 * wall pairs' batch (walls: only the inputs FORCE_WALL_INPUT names). */
#define FORCE_DEFINE_SEARCH(name, GROUPS)                                                         \
    static inline int FORCE_FN(search_##name)(const struct sph_run *run, int k2, int j0, int j1,  \
                                              int j2, int j3, int i, sph_pos xi,                  \
                                              SPH_3D(sph_pos yi, ) sph_pos zi,                    \
                                              struct pair_batch *b)                               \
    {                                                                                             \
        PAIR_WHEN_DECLARE_GROUPS(run, GROUPS);                                                    \
        return FORCE_FN(search_body)(run, k2, j0, j1, j2, j3, i, xi, SPH_3D(yi, ) zi, b, tensile, \
                                     sps, grad, diff, sound, 0);                                  \
    }
static inline __attribute__((always_inline)) int
FORCE_FN(search_body)(const struct sph_run *run, int k2, int j0, int j1, int j2, int j3, int i,
                      sph_pos xi, SPH_3D(sph_pos yi,) sph_pos zi, struct pair_batch *b,
                      const int tensile, const int sps, const int grad, const int diff,
                      const int sound, const int walls)
{
    const struct sph_cells *c = &run->cells;
    const struct sph_particles *p = &run->p;
    const sph_pos *cx = c->cx[k2], *cz = c->cz[k2];
    SPH_3D(const sph_pos *cy = c->cy[k2];)
    const int *list = c->list[k2];
    const sph_real *const *v = c->view[k2];
    const __m512d vxi = _mm512_set1_pd(xi), vzi = _mm512_set1_pd(zi);
    SPH_3D(const __m512d vyi = _mm512_set1_pd(yi);)
    const __m512d vlim = _mm512_set1_pd(run->par.fourh2), vmin = _mm512_set1_pd(1.e-18);
    const __m256i vi = _mm256_set1_epi32(i);
    (void)v;
    (void)tensile;
    (void)sps;
    (void)grad;
    (void)diff;
    (void)sound;
    (void)walls;
    const int dsph = diff && run->par.dd_dsph;
    const int ddwalls = diff && run->par.dd_walls;
    (void)dsph;
    (void)ddwalls;
/* whether the search forms an input */
#define FORCE_TAKES(name, when) ((when) && (!walls || FORCE_WALL_INPUT(IN_##name)))
    /* per input: i's value, broadcast, and (in locals: the vector stores
     * may alias anything, so pointers read through memory would be
     * reloaded on every iteration) the field read; the batch columns are
     * addressed from the batch itself (one register for all of them) */
#define FORCE_SETUP(a, name, view, how, when)                                                     \
    const __m512d FORCE_CAT(vi_, name) =                                                          \
        _mm512_set1_pd(FORCE_TAKES(name, when) ? VIEW_VALUE_##view(p, i) : 0);                    \
    const sph_real *FORCE_CAT(src_, name) =                                                       \
        FORCE_NEEDS_VIEW_##how && FORCE_TAKES(name, when) ? v[VIEW_##view] : NULL;                \
    (void)FORCE_CAT(src_, name);                                                                  \
    (void)FORCE_CAT(vi_, name);
    FORCE_INPUTS(FORCE_SETUP, _)
#undef FORCE_SETUP

    const int n0 = b->n;
    int n = n0;
    /* i and its own inputs (how I) are the same for every pair found: with
     * two or more own inputs (the SPS terms' m_i and V_i) written once over
     * the pairs after the loop, whole vectors (the batch has the slack),
     * instead of on every candidate vector with a pair; with fewer the
     * stores saved do not pay for the second loop (measured: Case3 0.979,
     * Case1 1.017 when both fill) */
#define FORCE_IS_I_SUB 0
#define FORCE_IS_I_ADD 0
#define FORCE_IS_I_J 0
#define FORCE_IS_I_I 1
#define FORCE_COUNT_OWN(a, name, view, how, when) +(FORCE_IS_I_##how && FORCE_TAKES(name, when))
    const int fill_after = (0 FORCE_INPUTS(FORCE_COUNT_OWN, _)) >= 2;
#undef FORCE_COUNT_OWN
/* the accepted lanes of x, stored from entry n of dst */
#define PUT(dst, x) _mm512_storeu_pd((dst) + n, _mm512_maskz_compress_pd(m, x))
#define FIELD(f) _mm512_maskz_loadu_pd(valid, (f) + jj)
#define FORCE_PUT_SUB(name)                                                                       \
    PUT(b->in[IN_##name], _mm512_sub_pd(FORCE_CAT(vi_, name), FIELD(FORCE_CAT(src_, name))))
#define FORCE_PUT_ADD(name)                                                                       \
    PUT(b->in[IN_##name], _mm512_add_pd(FORCE_CAT(vi_, name), FIELD(FORCE_CAT(src_, name))))
#define FORCE_PUT_J(name) PUT(b->in[IN_##name], FIELD(FORCE_CAT(src_, name)))
#define FORCE_PUT_I(name)                                                                         \
    if (!fill_after)                                                                              \
        _mm512_storeu_pd(b->in[IN_##name] + n, FORCE_CAT(vi_, name));
#define FORCE_PUT(a, name, view, how, when)                                                       \
    if (FORCE_TAKES(name, when))                                                                  \
        FORCE_PUT_##how(name);
    /* the two stretches [j0, j1) and [j2, j3), one setup */
    for (int stretch = 0; stretch < 2; stretch++) {
        const int lo = stretch ? j2 : j0, hi = stretch ? j3 : j1;
        for (int jj = lo; jj < hi; jj += 8) {
            __mmask8 valid;
            __m512d dx, dz;
            SPH_3D(__m512d dy;)
            const __mmask8 m = pair_search_test8(cx, SPH_3D(cy,) cz, jj, hi, vxi, SPH_3D(vyi,) vzi,
                                                 vlim, vmin, &valid, &dx, SPH_3D(&dy,) &dz);
            if (!m)
                continue;
            const __m256i vj =
                _mm256_maskz_compress_epi32(m, _mm256_maskz_loadu_epi32(valid, list + jj));
            _mm256_storeu_si256((__m256i *)(b->j + n), vj);
            if (!fill_after)
                _mm256_storeu_si256((__m256i *)(b->i + n), vi);
            PUT(b->drx, dx);
            SPH_3D(PUT(b->dry, dy);)
            PUT(b->drz, dz);
            FORCE_INPUTS(FORCE_PUT, _)
            n += __builtin_popcount(m);
        }
    }
#define FORCE_FILL_SUB(name)
#define FORCE_FILL_ADD(name)
#define FORCE_FILL_J(name)
#define FORCE_FILL_I(name) _mm512_storeu_pd(b->in[IN_##name] + q, FORCE_CAT(vi_, name));
#define FORCE_FILL(a, name, view, how, when)                                                      \
    if (FORCE_TAKES(name, when)) {                                                                \
        FORCE_FILL_##how(name)                                                                    \
    }
    for (int q = n0; fill_after && q < n; q += 8) {
        _mm256_storeu_si256((__m256i *)(b->i + q), vi);
        FORCE_INPUTS(FORCE_FILL, _)
    }
#undef FORCE_FILL
#undef FORCE_FILL_SUB
#undef FORCE_FILL_ADD
#undef FORCE_FILL_J
#undef FORCE_FILL_I
#undef FORCE_IS_I_SUB
#undef FORCE_IS_I_ADD
#undef FORCE_IS_I_J
#undef FORCE_IS_I_I
#undef FORCE_PUT
#undef FORCE_PUT_SUB
#undef FORCE_PUT_ADD
#undef FORCE_PUT_J
#undef FORCE_PUT_I
#undef PUT
#undef FIELD
#undef FORCE_TAKES
    return n - n0;
}
PAIR_GROUP_SETS(FORCE_DEFINE_SEARCH)
#undef FORCE_DEFINE_SEARCH
#if FORCE_WALL_BATCH
static inline int FORCE_FN(search_walls)(const struct sph_run *run, int k2, int j0, int j1, int j2,
                                         int j3, int i, sph_pos xi, SPH_3D(sph_pos yi,) sph_pos zi,
                                         struct pair_batch *b)
{
    return FORCE_FN(search_body)(run, k2, j0, j1, j2, j3, i, xi, SPH_3D(yi,) zi, b, 0, 0, 0, 0, 0,
                                 1);
}
#endif

static inline int FORCE_FN(search)(const struct sph_run *run, int k2, int j0, int j1, int j2,
                                   int j3, int i, sph_pos xi, SPH_3D(sph_pos yi,) sph_pos zi,
                                   struct pair_batch *b)
{
#if FORCE_WALL_BATCH
    if (b->walls)
        return FORCE_FN(search_walls)(run, k2, j0, j1, j2, j3, i, xi, SPH_3D(yi,) zi, b);
#endif
    const unsigned groups = PAIR_RUN_GROUPS(run);
#define FORCE_SEARCH_CALL(name, GROUPS)                                                           \
    if (groups == (GROUPS))                                                                       \
        return FORCE_FN(search_##name)(run, k2, j0, j1, j2, j3, i, xi, SPH_3D(yi, ) zi, b);
    PAIR_GROUP_SETS(FORCE_SEARCH_CALL)
#undef FORCE_SEARCH_CALL
    return 0;
}
#endif

/* The terms pass (pass 1b): the kernel and the body's terms of every pair,
 * vectorised, in one loop (intermediates stay in registers); KFN, TENSILE,
 * VISCOSITY, KGC and DIFF are constants in each copy, one per (kernel,
 * viscosity, tensile, kernel-gradient correction, density diffusion),
 * chosen per batch. With DIFF each pair knows whether both its particles
 * are fluid (pair_io.fluid_pair: the diffusion's pairs). With KGC each
 * side's gradient is its L times grad W (kernel_correction_kgc.h). Keeps
 * the fluid particle's grad W in the batch for FORCE_WALLS. Returns the
 * running maximum of v.r/(r^2 + eta^2). */
#ifdef FORCE_WALLS
#define FORCE_KEEP_GRAD 1
#else
#define FORCE_KEEP_GRAD 0
#endif
#define FORCE_TERMS_PASS(KFN, TENSILE, VISCOSITY, KGC, DIFF)                                      \
    do {                                                                                          \
        _Pragma("omp simd reduction(max : vdt)") for (int q = 0; q < n; q++)                      \
        {                                                                                         \
            const sph_pos drx = b->drx[q], drz = b->drz[q];                                       \
            SPH_3D(const sph_pos dry = b->dry[q];)                                                \
            const sph_real rr2 = (sph_real)(drx * drx SPH_3D(+dry * dry) + drz * drz);            \
            sph_real w, f, fxi, fzi, fxj, fzj;                                                    \
            KFN(k, rr2, &w, &f);                                                                  \
            const sph_real fx = KERNEL_GRAD(f, drx), fz = KERNEL_GRAD(f, drz);                    \
            SPH_3D(const sph_real fy = KERNEL_GRAD(f, dry);)                                      \
            if (KGC && SPH_DIM == 2) {                                                            \
                kgc_apply(&run->p, b->i[q], fx, fz, &fxi, &fzi);                                  \
                kgc_apply(&run->p, b->j[q], fx, fz, &fxj, &fzj);                                  \
            } else {                                                                              \
                fxi = fxj = fx;                                                                   \
                fzi = fzj = fz;                                                                   \
            }                                                                                     \
            if (FORCE_KEEP_GRAD) {                                                                \
                const int jb_ = b->j[q] < k->nb;                                                  \
                b->frx[q] = jb_ ? fxi : fxj;                                                      \
                b->frz[q] = jb_ ? fzi : fzj;                                                      \
            }                                                                                     \
            const struct pair_geom g = {drx, SPH_3D(dry, ) drz, rr2, w,   fxi,                    \
                                        SPH_3D(fy, ) fzi, fxj, SPH_3D(fy, ) fzj};                 \
            const sph_real fluid_ =                                                               \
                DIFF && b->i[q] >= k->nb && b->j[q] >= k->nb ? R(1.0) : R(0.0);                   \
            struct pair_io io = {&b->in[0][q], &b->ti[0][q], &b->tj[0][q],                        \
                                 SPH_BATCH_LD,  SPH_BATCH_LD, PAIR_FOLDS, fluid_};                \
            vdt = r_max(FORCE_TERMS(k, TENSILE, VISCOSITY, DIFF, &g, &io), vdt);                  \
        }                                                                                         \
    } while (0)

/* a case per viscosity this solver implements, kname the kernel's name
 * (passed through the list) */
/* The copies compiled are only those a run can take, for the build's
 * time: density diffusion not in legacy-exact builds (load.c refuses it
 * there), KGC not in 3D (sph_axes.h: D2), the tensile correction only with
 * the kernels that apply it (Gaussian and cubic: kernel_init), so that the
 * branches below fold and the dead copies are never optimised. */
#define FORCE_KERNEL_TENSILE_gaussian 1
#define FORCE_KERNEL_TENSILE_quadratic 0
#define FORCE_KERNEL_TENSILE_cubic 1
#define FORCE_KERNEL_TENSILE_wendland 0
#define FORCE_TERMS_PASS_D(KFN, TENSILE, VISCOSITY, KGC)                                          \
    do {                                                                                          \
        if (!SPH_LEGACY_EXACT && diff)                                                            \
            FORCE_TERMS_PASS(KFN, TENSILE, VISCOSITY, KGC, 1);                                    \
        else                                                                                      \
            FORCE_TERMS_PASS(KFN, TENSILE, VISCOSITY, KGC, 0);                                    \
    } while (0)
#define FORCE_VISC_CASE_YES(kname, VNAME, value)                                                  \
    case value:                                                                                   \
        if (SPH_DIM == 2 && kgc) {                                                                \
            if (FORCE_KERNEL_TENSILE_##kname && k->tensile)                                       \
                FORCE_TERMS_PASS_D(kernel_##kname, 1, VISCOSITY_##VNAME, 1);                      \
            else                                                                                  \
                FORCE_TERMS_PASS_D(kernel_##kname, 0, VISCOSITY_##VNAME, 1);                      \
        } else if (FORCE_KERNEL_TENSILE_##kname && k->tensile) {                                  \
            FORCE_TERMS_PASS_D(kernel_##kname, 1, VISCOSITY_##VNAME, 0);                          \
        } else {                                                                                  \
            FORCE_TERMS_PASS_D(kernel_##kname, 0, VISCOSITY_##VNAME, 0);                          \
        }                                                                                         \
        break;
#define FORCE_VISC_CASE_NO(kname, VNAME, value)
#if SPH_DIM == 3
#define FORCE_VISC_CASE_D2(kname, VNAME, value)
#else
#define FORCE_VISC_CASE_D2 FORCE_VISC_CASE_YES
#endif
#define FORCE_VISC_CASE(kname, VNAME, vname, value, text, SOLVER)                                 \
    FORCE_VISC_CASE_##SOLVER(kname, VNAME, value)
/* the terms pass of one kernel: force_terms_<kernel>_<body> */
#define FORCE_DEFINE_TERMS(KNAME, kname)                                                          \
    static sph_real FORCE_FN(FORCE_CAT(terms_, kname))(const struct sph_run *run,                 \
                                                       struct pair_batch *b, sph_real vdt)        \
    {                                                                                             \
        const struct sph_params *k = &run->par;                                                   \
        const int n = (b->n + 7) & ~7; /* whole vectors: the batch is padded (batch) */          \
        const int kgc = SPH_OPT(run, kernel_correction) == KERNEL_CORRECTION_KGC;                 \
        const int diff = SPH_OPT(run, density_diffusion) != DENSITY_DIFFUSION_NONE;               \
        switch (SPH_OPT(run, viscosity)) {                                                        \
            SPH_VISCOSITY_LIST(FORCE_VISC_CASE, kname)                                            \
        }                                                                                         \
        return vdt;                                                                               \
    }
SPH_KERNEL_LIST(SPH_OPTION_EACH, FORCE_DEFINE_TERMS)
#undef FORCE_DEFINE_TERMS

#if FORCE_WALL_BATCH
/* The wall pairs' kernel pass: grad W as each pair's fluid particle sees
 * it (with KGC its L times grad W, as the terms pass keeps it for
 * FORCE_WALLS), into frx, frz; one copy per kernel */
#define FORCE_GRADS_PASS(KFN, KGC)                                                                \
    do {                                                                                          \
        _Pragma("omp simd") for (int q = 0; q < n; q++)                                           \
        {                                                                                         \
            const sph_pos drx = b->drx[q], drz = b->drz[q];                                       \
            const sph_real rr2 = (sph_real)(drx * drx + drz * drz);                               \
            sph_real w, f, gx, gz;                                                                \
            KFN(k, rr2, &w, &f);                                                                  \
            const sph_real fx = KERNEL_GRAD(f, drx), fz = KERNEL_GRAD(f, drz);                    \
            if (KGC) {                                                                            \
                kgc_apply(&run->p, b->j[q] < k->nb ? b->i[q] : b->j[q], fx, fz, &gx, &gz);       \
            } else {                                                                              \
                gx = fx;                                                                          \
                gz = fz;                                                                          \
            }                                                                                     \
            b->frx[q] = gx;                                                                       \
            b->frz[q] = gz;                                                                       \
        }                                                                                         \
    } while (0)
#define FORCE_DEFINE_GRADS(KNAME, kname)                                                          \
    static void FORCE_FN(FORCE_CAT(grads_, kname))(const struct sph_run *run,                     \
                                                   struct pair_batch *b)                          \
    {                                                                                             \
        const struct sph_params *k = &run->par;                                                   \
        const int n = (b->n + 7) & ~7;                                                            \
        if (SPH_OPT(run, kernel_correction) == KERNEL_CORRECTION_KGC)                             \
            FORCE_GRADS_PASS(kernel_##kname, 1);                                                  \
        else                                                                                      \
            FORCE_GRADS_PASS(kernel_##kname, 0);                                                  \
    }
SPH_KERNEL_LIST(SPH_OPTION_EACH, FORCE_DEFINE_GRADS)
#undef FORCE_DEFINE_GRADS
#undef FORCE_GRADS_PASS

static void FORCE_FN(grads)(const struct sph_run *run, struct pair_batch *b)
{
#define FORCE_KERNEL_CALL(KNAME, kname)                                                           \
    FORCE_FN(FORCE_CAT(grads_, kname))(run, b);                                                   \
    return;
    switch (SPH_OPT(run, kernel)) {
        SPH_KERNEL_LIST(SPH_OPTION_CASE, FORCE_KERNEL_CALL)
    }
#undef FORCE_KERNEL_CALL
}

/* The wall pairs' accelerations (FORCE_WALL_TERMS) into their fluid
 * particles' sums, pair after pair in the order found: lanes 0 and 1 of
 * the records (ax, az: pair_records.h), or the arrays themselves */
static void FORCE_FN(wall_apply)(struct sph_run *run, const struct pair_batch *b)
{
    const int nb = run->par.nb;
#if SPH_PAIR_RECORDS
    double *acc = run->cells.acc;
    const size_t width = (size_t)run->cells.acc_width;
#endif
    for (int q = 0; q < b->n; q++) {
        const int f = b->j[q] < nb ? b->i[q] : b->j[q];
#if SPH_PAIR_RECORDS
        double *a = acc + (size_t)f * width;
        a[0] += b->ti[0][q];
        a[1] += b->ti[1][q];
#else
        run->p.ax[f] += b->ti[0][q];
        run->p.az[f] += b->ti[1][q];
#endif
    }
}
#endif

static sph_real FORCE_FN(terms)(const struct sph_run *run, struct pair_batch *b, sph_real vdt)
{
#define FORCE_KERNEL_CALL(KNAME, kname) return FORCE_FN(FORCE_CAT(terms_, kname))(run, b, vdt);
    switch (SPH_OPT(run, kernel)) {
        SPH_KERNEL_LIST(SPH_OPTION_CASE, FORCE_KERNEL_CALL)
    }
#undef FORCE_KERNEL_CALL
    return vdt;
}

/* the accumulation (pass 2): pair after pair; particle i's sums stay in
 * registers while its consecutive pairs run. One copy per set of term
 * groups (pair_terms.h), so a run adds only the terms it has. On AVX-512
 * (the default build) the same additions as records (pair_records.h). */
#if SPH_PAIR_RECORDS
#define FORCE_DEFINE_APPLY(name, GROUPS)                                                          \
    static void FORCE_FN(apply_##name)(struct sph_run * run, struct pair_batch * b)               \
    {                                                                                             \
        struct pair_lanes l;                                                                      \
        const int hi = ((GROUPS) & PAIR_GROUP_GRAD) != 0;                                         \
        pair_lanes_of(NULL, GROUPS, &l);                                                          \
        pair_records_apply(run->cells.acc, b->i, b->j, b->n, &b->ti[0][0], &b->tj[0][0],          \
                           SPH_BATCH_LD, &l, hi);                                                 \
    }
#else
#define FORCE_DEFINE_APPLY(name, GROUPS)                                                          \
    static void FORCE_FN(apply_##name)(struct sph_run * run, struct pair_batch * b)               \
    {                                                                                             \
        struct sph_particles *p = &run->p;                                                        \
        int cur = b->i[0];                                                                        \
        struct pair_acc acc, aj;                                                                  \
        pair_acc_load(p, cur, &acc, GROUPS);                                                      \
        for (int q = 0; q < b->n; q++) {                                                          \
            const int i = b->i[q], j = b->j[q];                                                   \
            if (i != cur) {                                                                       \
                pair_acc_store(p, cur, &acc, GROUPS);                                             \
                cur = i;                                                                          \
                pair_acc_load(p, cur, &acc, GROUPS);                                              \
            }                                                                                     \
            pair_acc_add_i(&acc, &b->ti[0][q], SPH_BATCH_LD, GROUPS, PAIR_FOLDS);                  \
            pair_acc_load(p, j, &aj, GROUPS);                                                     \
            pair_acc_add_j(&aj, &b->tj[0][q], SPH_BATCH_LD, GROUPS, PAIR_FOLDS);                   \
            pair_acc_store(p, j, &aj, GROUPS);                                                    \
        }                                                                                         \
        pair_acc_store(p, cur, &acc, GROUPS);                                                     \
    }
#endif
PAIR_GROUP_SETS(FORCE_DEFINE_APPLY)
#undef FORCE_DEFINE_APPLY

static void FORCE_FN(apply)(struct sph_run *run, struct pair_batch *b)
{
    const unsigned groups = PAIR_RUN_GROUPS(run);
#define FORCE_APPLY_CALL(name, GROUPS)                                                            \
    if (groups == (GROUPS)) {                                                                     \
        FORCE_FN(apply_##name)(run, b);                                                           \
        return;                                                                                   \
    }
    PAIR_GROUP_SETS(FORCE_APPLY_CALL)
#undef FORCE_APPLY_CALL
}

/* runs and empties a batch */
static void FORCE_FN(batch)(struct sph_run *run, struct force_ctx *ctx, struct pair_batch *b)
{
    if (!FORCE_GATHERING_SEARCH || b->given_dr) {
        const sph_pos *x = run->p.x, *z = run->p.z;
        SPH_3D(const sph_pos *y = run->p.y;)
        PAIR_WHEN_DECLARE(run);
        for (int q = 0; q < b->n; q++) {
            const int i = b->i[q], j = b->j[q];
            if (!b->given_dr) {
                b->drx[q] = x[i] - x[j];
                SPH_3D(b->dry[q] = y[i] - y[j];)
                b->drz[q] = z[i] - z[j];
            }
            PAIR_GATHER(FORCE_INPUTS, &run->p, i, j, &b->in[0][q], SPH_BATCH_LD);
        }
    }
    if (b->n == 0)
        return;
    /* pad the batch to whole vectors with copies of its last pair, so
     * that the terms pass has no scalar remainder: the copies' terms are
     * never added, and their v.r/(r^2 + eta^2) is the last pair's */
    for (int q = b->n; q < ((b->n + 7) & ~7); q++) {
        b->i[q] = b->i[b->n - 1];
        b->j[q] = b->j[b->n - 1];
        b->drx[q] = b->drx[b->n - 1];
        SPH_3D(b->dry[q] = b->dry[b->n - 1];)
        b->drz[q] = b->drz[b->n - 1];
        for (int f = 0; f < PAIR_INPUTS; f++)
            b->in[f][q] = b->in[f][b->n - 1];
    }
#if FORCE_WALL_BATCH
    if (b->walls) {
        FORCE_FN(grads)(run, b);
        ctx->visc_dt = FORCE_WALL_TERMS(run, b, ctx->visc_dt);
        FORCE_FN(wall_apply)(run, b);
        b->n = 0;
        return;
    }
#endif
    ctx->visc_dt = FORCE_FN(terms)(run, b, ctx->visc_dt);
#ifdef FORCE_WALLS
    /* with a wall pairs' batch, only the batches across the x-periodic
     * seam mix wall pairs with the others */
    if (!FORCE_WALL_BATCH || b->given_dr)
        FORCE_WALLS(run, b);
#endif
    FORCE_FN(apply)(run, b);
    b->n = 0;
}

/* in the sweep's region, before the pairs: the includer's pass, then
 * (once every thread is done with it) the views' copies */
static void FORCE_FN(before)(struct sph_run *run)
{
#ifdef FORCE_BEFORE
    FORCE_BEFORE(run);
#endif
    if (FORCE_FN(views_copies)(run, KIND_BOUNDARY) || FORCE_FN(views_copies)(run, KIND_FLUID)) {
#pragma omp barrier
        FORCE_FN(views_copy)(run);
    }
}
#define SWEEP_BEFORE(run) FORCE_FN(before)(run)
#ifdef FORCE_AFTER
#define SWEEP_AFTER(run) FORCE_AFTER(run)
#endif

#define SWEEP_NAME FORCE_FN(sweep)
#define SWEEP_BATCH FORCE_FN(batch)
#define SWEEP_CTX_TYPE struct force_ctx
#define SWEEP_CTX_INIT(run, c)                                                                    \
    ((c)->visc_dt = 0, (c)->batch.n = 0, (c)->batch.given_dr = 0, (c)->batch.walls = 0,           \
     (c)->walls.n = 0, (c)->walls.given_dr = 0, (c)->walls.walls = 1)
#define SWEEP_CTX_MERGE(run, ctx, c) ((ctx)->visc_dt = r_max((c)->visc_dt, (ctx)->visc_dt))
#define SWEEP_BATCH_OF(ctx) (&(ctx)->batch)
#if FORCE_WALL_BATCH
#define SWEEP_WALL_BATCH_OF(ctx) (&(ctx)->walls)
#endif
#if FORCE_GATHERING_SEARCH
/* (i's position: xi_, [yi_,] zi_ in the sweep's scope, sweep.h) */
#define SWEEP_SEARCH_RANGE(run, b, k2, j0, j1, i)                                                 \
    FORCE_FN(search)(run, k2, j0, j1, 0, 0, i, xi_, SPH_3D(yi_, ) zi_, b)
#define SWEEP_SEARCH_RANGE2(run, b, k2, j0, j1, j2, j3, i)                                        \
    FORCE_FN(search)(run, k2, j0, j1, j2, j3, i, xi_, SPH_3D(yi_, ) zi_, b)
#endif
#ifdef FORCE_BOUNDARY_PAIRS
#define SWEEP_BOUNDARY_PAIRS(run) FORCE_BOUNDARY_PAIRS(run)
#endif
#include "../sweep.h"
#ifdef SWEEP_BOUNDARY_PAIRS
#undef SWEEP_BOUNDARY_PAIRS
#endif
#undef SWEEP_BEFORE
#ifdef SWEEP_AFTER
#undef SWEEP_AFTER
#endif
#undef SWEEP_NAME
#undef SWEEP_BATCH
#undef SWEEP_CTX_TYPE
#undef SWEEP_CTX_INIT
#undef SWEEP_CTX_MERGE
#undef SWEEP_BATCH_OF
#ifdef SWEEP_WALL_BATCH_OF
#undef SWEEP_WALL_BATCH_OF
#endif
#undef SWEEP_SEARCH_RANGE
#undef SWEEP_SEARCH_RANGE2

#undef FORCE_TERMS_PASS
#undef FORCE_TERMS_PASS_D
#undef FORCE_KEEP_GRAD
#undef FORCE_VISC_CASE
#undef FORCE_VISC_CASE_YES
#undef FORCE_VISC_CASE_NO
#undef FORCE_VISC_CASE_D2
#undef FORCE_GATHERING_SEARCH
#undef FORCE_WALL_BATCH
#ifdef FORCE_WALL_INPUT_NONE
#undef FORCE_WALL_INPUT
#undef FORCE_WALL_INPUT_NONE
#endif
#undef FORCE_NEEDS_VIEW_SUB
#undef FORCE_NEEDS_VIEW_ADD
#undef FORCE_NEEDS_VIEW_J
#undef FORCE_NEEDS_VIEW_I
#undef FORCE_FN
#undef FORCE_CAT
#undef FORCE_CAT2
