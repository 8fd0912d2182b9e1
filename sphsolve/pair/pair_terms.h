/* The vocabulary of the pair interaction, shared by every pair body and
 * every physics term (SOLVER_SPEC.md §4.4-4.8).
 *
 * A pair body (boundary/pair_<boundary>.h) is composed of per-axis terms,
 * each with one signature per axis:
 *   pressure   sph_real pressure_term(k, tensile, g, c)  -> P_i/rho_i^2 + P_j/rho_j^2 [+ R f^4]
 *   viscosity  struct pair_work viscosity_<name>_term(k, g, c) -> its energy terms
 *   boundary   the body itself (repulsive: the wall force)
 *   rates      pair_rates_term(k, g, c, pressure work, viscous work): energy, continuity, XSPH
 * where k is the run's constants, g the pair's geometry and kernel values,
 * and c the pair's gathered inputs and its terms for both particles.
 *
 * The batch (pair_batch.h) runs a body in passes: the search finds the
 * pairs and gathers the inputs listed here (PAIR_INPUT_LIST), the kernel
 * pass forms W and grad W, the body's pass writes the terms (TERM_*), and
 * the accumulation adds the terms to both particles' sums in the order of
 * PAIR_TERM_LIST. A term writes only its own slots, so terms compose
 * without knowing each other, and none knows whether a neighbour lies
 * across the x-periodic seam (its separation comes to the image already)
 * or, later, is a ghost copy of another rank's particle. */
#ifndef SPH_PAIR_TERMS_H
#define SPH_PAIR_TERMS_H

#include "../pair_batch.h"
#include "../run.h"

/* Monaghan (2000) tensile correction: R_i = 0.01 P_i/rho_i^2 under
 * positive pressure, 0.2 |P_i|/rho_i^2 under negative pressure */
SPH_PAIR_FN sph_real tensile_r(const struct sph_particles *p, int i)
{
    return p->p[i] > 0 ? R(0.01) * p->pr[i] : R(0.2) * r_fabs(p->pr[i]);
}

/* the value of each particle field of SPH_VIEW_LIST (run.h) */
#define VIEW_VALUE_U(p, i) ((p)->u[i])
#define VIEW_VALUE_W(p, i) ((p)->w[i])
#define VIEW_VALUE_V(p, i) ((p)->v[i])
#define VIEW_VALUE_RHO(p, i) ((p)->rho[i])
#define VIEW_VALUE_CS(p, i) ((p)->cs[i])
#define VIEW_VALUE_PR(p, i) ((p)->pr[i])
#define VIEW_VALUE_M(p, i) ((p)->m[i])
#define VIEW_VALUE_TR(p, i) tensile_r(p, i)
#define VIEW_VALUE_TXX(p, i) ((p)->txx[i])
#define VIEW_VALUE_TXZ(p, i) ((p)->txz[i])
#define VIEW_VALUE_TZZ(p, i) ((p)->tzz[i])
#define VIEW_VALUE_PVOL(p, i) ((p)->pvol[i])
#define VIEW_VALUE_DGX(p, i) ((p)->dsph_gx[i])
#define VIEW_VALUE_DGY(p, i) ((p)->dsph_gy[i])
#define VIEW_VALUE_DGZ(p, i) ((p)->dsph_gz[i])
#define VIEW_VALUE_DDI(p, i) ((p)->dd_inner[i])
/* the particle array of each, NULL for the computed ones */
#define VIEW_ARRAY_U(p) ((p)->u)
#define VIEW_ARRAY_W(p) ((p)->w)
#define VIEW_ARRAY_V(p) ((p)->v)
#define VIEW_ARRAY_RHO(p) ((p)->rho)
#define VIEW_ARRAY_CS(p) ((p)->cs)
#define VIEW_ARRAY_PR(p) ((p)->pr)
#define VIEW_ARRAY_M(p) ((p)->m)
#define VIEW_ARRAY_TR(p) ((const sph_real *)NULL)
#define VIEW_ARRAY_TXX(p) ((p)->txx)
#define VIEW_ARRAY_TXZ(p) ((p)->txz)
#define VIEW_ARRAY_TZZ(p) ((p)->tzz)
#define VIEW_ARRAY_PVOL(p) ((p)->pvol)
#define VIEW_ARRAY_DGX(p) ((p)->dsph_gx)
#define VIEW_ARRAY_DGY(p) ((p)->dsph_gy)
#define VIEW_ARRAY_DGZ(p) ((p)->dsph_gz)
#define VIEW_ARRAY_DDI(p) ((p)->dd_inner)
/* such an array from slot first on (NULL for none) */
static inline const sph_real *pair_view_at(const sph_real *a, int first)
{
    return a ? a + first : NULL;
}

/* Groups of terms: the basic scheme's, and those only some options add.
 * A pair body's accumulation is compiled per set of groups (force_sweep.h),
 * so a run without them neither adds nor stores them. */
enum {
    PAIR_GROUP_BASE = 1,
    PAIR_GROUP_SPS = 2,  /* the sub-particle-scale stress force */
    PAIR_GROUP_GRAD = 4, /* the CSPH velocity gradients */
    PAIR_GROUP_DIFF = 8, /* density diffusion (diffusion/density_diffusion.h) */
};
/* the sets compiled: X(name, groups) */
#define PAIR_GROUP_SETS(X)                                                                        \
    X(base, PAIR_GROUP_BASE)                                                                      \
    X(sps, PAIR_GROUP_BASE | PAIR_GROUP_SPS | PAIR_GROUP_GRAD)                                    \
    X(diff, PAIR_GROUP_BASE | PAIR_GROUP_DIFF)                                                    \
    X(sps_diff, PAIR_GROUP_BASE | PAIR_GROUP_SPS | PAIR_GROUP_GRAD | PAIR_GROUP_DIFF)

static inline unsigned pair_term_groups(int viscosity, int density_diffusion)
{
    return (viscosity == VISCOSITY_LAMINAR_SPS ? PAIR_GROUP_SPS | PAIR_GROUP_GRAD : 0u) |
           (density_diffusion != DENSITY_DIFFUSION_NONE ? PAIR_GROUP_DIFF : 0u) | PAIR_GROUP_BASE;
}
/* the run's */
#define PAIR_RUN_GROUPS(run)                                                                      \
    pair_term_groups(SPH_OPT(run, viscosity), SPH_OPT(run, density_diffusion))

/* The run constants the `when` column of an input list may name: tensile
 * (the kernel's correction), sps, grad and diff (the groups above), sound:
 * whether the viscosity may read the sound speeds (the artificial one
 * does; it never runs with the SPS group), dsph: delta-SPH's density
 * diffusion (a member of the diff group that also reads the gradients),
 * and ddwalls: the diffusion leaves the fluid beside dynamic boundaries
 * alone (it reads each particle's dd_inner). */
#define PAIR_WHEN_DECLARE(run) PAIR_WHEN_DECLARE_GROUPS(run, PAIR_RUN_GROUPS(run))
/* the same with the groups given: a constant in code compiled per group set */
#define PAIR_WHEN_DECLARE_GROUPS(run, GROUPS)                                                     \
    const int tensile = (run)->par.tensile;                                                       \
    const int sps = ((GROUPS) & PAIR_GROUP_SPS) != 0;                                             \
    const int grad = ((GROUPS) & PAIR_GROUP_GRAD) != 0;                                           \
    const int diff = ((GROUPS) & PAIR_GROUP_DIFF) != 0;                                           \
    const int sound = ((GROUPS) & PAIR_GROUP_SPS) == 0;                                           \
    const int dsph = diff && (run)->par.dd_dsph;                                                  \
    const int ddwalls = diff && (run)->par.dd_walls;                                              \
    (void)dsph;                                                                                   \
    (void)ddwalls;                                                                                \
    (void)tensile;                                                                                \
    (void)sps;                                                                                    \
    (void)grad;                                                                                   \
    (void)diff;                                                                                   \
    (void)sound

/* The inputs a pair's terms may read, gathered once per pair into the
 * batch. Which of them a body reads, and how each is formed from the two
 * particles' VIEW fields, its input list says:
 *   X(arg, INPUT, VIEW field, how, when)
 * how: SUB f_i - f_j, ADD f_i + f_j, I f_i, J f_j; when: an expression of
 * the body's constants (tensile), 1 for always. */
#define PAIR_INPUT_LIST(X)                                                                        \
    X(DUX)     /* u_i - u_j */                                                                    \
    SPH_3D(X(DUY)) /* v_i - v_j */                                                                \
    X(DUZ)     /* w_i - w_j */                                                                    \
    X(RHO_SUM) /* rho_i + rho_j */                                                                \
    X(CS_SUM)  /* c_i + c_j */                                                                    \
    X(PR_SUM)  /* P_i/rho_i^2 + P_j/rho_j^2 */                                                    \
    X(TENSILE) /* R_i + R_j of the tensile correction */                                          \
    X(MI)                                                                                         \
    X(MJ)                                                                                         \
    X(TXX_SUM) /* tau_xx/rho of i plus j (sub-particle-scale stresses) */                        \
    X(TXZ_SUM)                                                                                    \
    X(TZZ_SUM)                                                                                    \
    X(VI) /* V_i = m_i/rho_i */                                                                   \
    X(VJ)                                                                                         \
    X(DRHO) /* rho_i - rho_j (density diffusion) */                                               \
    X(DGX_SUM) /* <grad rho>_i + <grad rho>_j (delta-SPH) */                                      \
    SPH_3D(X(DGY_SUM))                                                                            \
    X(DGZ_SUM)                                                                                    \
    X(DDI_I) /* 1 where i takes density diffusion, 0 beside a dynamic boundary */                 \
    X(DDI_J)
enum {
#define PAIR_INPUT_ENUM(name) IN_##name,
    PAIR_INPUT_LIST(PAIR_INPUT_ENUM)
#undef PAIR_INPUT_ENUM
    PAIR_INPUTS
};
#define PAIR_HOW_SUB(a, b) ((a) - (b))
#define PAIR_HOW_ADD(a, b) ((a) + (b))
#define PAIR_HOW_I(a, b) (a)
#define PAIR_HOW_J(a, b) (b)

/* The scalar gather of pair (i, j) into in[IN_* x stride] by a body's
 * input list (the AVX-512 search of pair/force_sweep.h forms the same
 * values, with the same operations); `tensile` must be in scope. */
#define PAIR_GATHER_ONE_(a, name, view, how, when)                                                \
    a.in[IN_##name * a.stride] =                                                                  \
        (when) ? PAIR_HOW_##how(VIEW_VALUE_##view(a.p, a.i), VIEW_VALUE_##view(a.p, a.j)) : R(0.0);
#define PAIR_GATHER(INPUTS, p_, i_, j_, in_, stride_)                                             \
    do {                                                                                          \
        const struct {                                                                            \
            const struct sph_particles *p;                                                        \
            int i, j;                                                                             \
            sph_real *in;                                                                         \
            int stride;                                                                           \
        } g_ = {p_, i_, j_, in_, stride_};                                                        \
        INPUTS(PAIR_GATHER_ONE_, g_)                                                              \
    } while (0)

/* The terms a pair adds to each particle's sums, in the order they are
 * added (the legacy's statement order: SOLVER_SPEC.md §4.4):
 *   X(TERM, accumulator, sign for i, sign for j, group, into)
 * Legacy-exact builds add each term on its own (its own rounded addition,
 * as the legacy). The default build first adds each term to the term
 * `into` of its accumulator (((P + S) + V) for the accelerations: the
 * terms pass as it writes them, PAIR_PUT_I below; the repulsive walls
 * write the folded values themselves), so every accumulator takes one
 * addition per pair and the in-order pass is one vector addition per
 * particle (pair_records.h). A term's signs are those of its `into`. */
#define PAIR_TERM_LIST(X)                                                                         \
    X(AX_P, ax, -, +, BASE, AX_P) /* m_other (P_i/rho_i^2 + P_j/rho_j^2 [+ tensile]) grad W */    \
    SPH_3D(X(AY_P, ay, -, +, BASE, AY_P))                                                         \
    X(AZ_P, az, -, +, BASE, AZ_P)                                                                 \
    X(AX_S, ax, -, +, SPS, AX_P) /* the sub-particle-scale stress force */                        \
    X(AZ_S, az, -, +, SPS, AZ_P)                                                                  \
    X(AX_V, ax, -, +, BASE, AX_P) /* the viscous acceleration */                                  \
    SPH_3D(X(AY_V, ay, -, +, BASE, AY_P))                                                         \
    X(AZ_V, az, -, +, BASE, AZ_P)                                                                 \
    X(TE, ate, +, +, BASE, TE)    /* m_other (pressure + viscous work) */                         \
    X(RHO, ar, +, +, BASE, RHO)   /* m_other v_ij . grad W */                                     \
    X(RHO_D, ar, +, +, DIFF, RHO) /* density diffusion: delta h c0 psi . grad W V_other */        \
    X(UX, ux, -, +, BASE, UX)     /* XSPH: (u_i - u_j) m_other W / rhobar */                      \
    SPH_3D(X(VX, vx, -, +, BASE, VX))                                                             \
    X(WX, wx, -, +, BASE, WX)                                                                     \
    X(DUDX, dudx, -, -, GRAD, DUDX) /* (u_i - u_j) V_other dW/dx */                               \
    X(DUDZ, dudz, -, -, GRAD, DUDZ)                                                               \
    X(DWDX, dwdx, -, -, GRAD, DWDX)                                                               \
    X(DWDZ, dwdz, -, -, GRAD, DWDZ)
enum {
#define PAIR_TERM_ENUM(name, acc, si, sj, group, into) TERM_##name,
    PAIR_TERM_LIST(PAIR_TERM_ENUM)
#undef PAIR_TERM_ENUM
    PAIR_TERMS
};

/* 1 where the terms of an accumulator are added together before the
 * in-order pass (the default build), 0 in legacy-exact builds */
#if SPH_LEGACY_EXACT
#define PAIR_FOLDS 0
#else
#define PAIR_FOLDS 1
#endif

_Static_assert(PAIR_INPUTS <= SPH_BATCH_INPUTS && PAIR_TERMS <= SPH_BATCH_TERMS,
               "pair_batch.h holds every pair input and term");

/* a particle's sums, kept in registers over a run of its pairs:
 * X(field, group) */
#define PAIR_ACC_LIST(X)                                                                          \
    X(ax, BASE) SPH_3D(X(ay, BASE)) X(az, BASE) X(ar, BASE) X(ate, BASE) X(ux, BASE)              \
    SPH_3D(X(vx, BASE)) X(wx, BASE) X(dudx, GRAD)                                                 \
    X(dudz, GRAD) X(dwdx, GRAD) X(dwdz, GRAD)
struct pair_acc {
#define PAIR_ACC_FIELD(f, group) sph_real f;
    PAIR_ACC_LIST(PAIR_ACC_FIELD)
#undef PAIR_ACC_FIELD
};

/* groups: a constant of the caller's instantiation, so the tests fold */
static inline void pair_acc_load(const struct sph_particles *p, int i, struct pair_acc *a,
                                 unsigned groups)
{
#define PAIR_ACC_LOAD(f, group)                                                                   \
    if (groups & PAIR_GROUP_##group)                                                              \
        a->f = p->f[i];
    PAIR_ACC_LIST(PAIR_ACC_LOAD)
#undef PAIR_ACC_LOAD
}

static inline void pair_acc_store(struct sph_particles *p, int i, const struct pair_acc *a,
                                  unsigned groups)
{
#define PAIR_ACC_STORE(f, group)                                                                  \
    if (groups & PAIR_GROUP_##group)                                                              \
        p->f[i] = a->f;
    PAIR_ACC_LIST(PAIR_ACC_STORE)
#undef PAIR_ACC_STORE
}

/* the terms of one pair added to i's sums (ti) or j's (tj): each term on
 * its own, or (folded) only the terms the others went into; folded and
 * groups are constants where it is inlined */
SPH_PAIR_FN void pair_acc_add_i(struct pair_acc *a, const sph_real *ti, int stride,
                                unsigned groups, int folded)
{
#define PAIR_ADD_I(name, acc, si, sj, group, into)                                                \
    if ((groups & PAIR_GROUP_##group) && (!folded || TERM_##into == TERM_##name))                 \
        a->acc = a->acc si ti[TERM_##name * stride];
    PAIR_TERM_LIST(PAIR_ADD_I)
#undef PAIR_ADD_I
}

SPH_PAIR_FN void pair_acc_add_j(struct pair_acc *a, const sph_real *tj, int stride,
                                unsigned groups, int folded)
{
#define PAIR_ADD_J(name, acc, si, sj, group, into)                                                \
    if ((groups & PAIR_GROUP_##group) && (!folded || TERM_##into == TERM_##name))                 \
        a->acc = a->acc sj tj[TERM_##name * stride];
    PAIR_TERM_LIST(PAIR_ADD_J)
#undef PAIR_ADD_J
}

/* A pair's geometry: separation r_ij = r_i - r_j, r^2, W and grad_i W as
 * each side sees it: (frx, [fry,] frz) on i's side, (frxj, [fryj,] frzj)
 * on j's (y in 3D builds: sph_dim.h). They are
 * the same vector unless a kernel-gradient correction (KGC) gives each
 * particle its own (kernel_correction/kernel_correction_kgc.h); i's terms
 * use i's, j's terms j's. */
struct pair_geom {
    sph_pos drx, SPH_3D(dry,) drz;
    sph_real rr2, wab, frx, SPH_3D(fry,) frz, frxj, SPH_3D(fryj,) frzj;
};

/* A pair's inputs (in[IN_* x stride]) and the terms it writes for i and j
 * (ti, tj[TERM_* x tstride]): the batch's columns for this pair. With
 * fold set (the default build's terms pass) a term is added to its `into`
 * as it is written, so that a batch holds the folded terms without a
 * second pass: the terms must then be written in list order (the bodies
 * call pressure, then viscosity, then rates) and the rows of the terms
 * folded away are left as they were. fold is a constant where inlined. */
struct pair_io {
    const sph_real *in;
    sph_real *ti, *tj;
    int stride, tstride;
    int fold;
    sph_real fluid_pair; /* 1 for two fluid particles, else 0 (with density diffusion) */
};
/* each term's `into` (PAIR_TERM_LIST) */
enum {
#define PAIR_TERM_INTO(name, acc, si, sj, group, into) INTO_##name = TERM_##into,
    PAIR_TERM_LIST(PAIR_TERM_INTO)
#undef PAIR_TERM_INTO
};
#define PAIR_IN(c, name) ((c)->in[IN_##name * (c)->stride])
#define PAIR_TI(c, name) ((c)->ti[TERM_##name * (c)->tstride])
#define PAIR_TJ(c, name) ((c)->tj[TERM_##name * (c)->tstride])
/* writing a term: PAIR_PUT_I(c, AX_P, value) */
#define PAIR_PUT_(t, c, name, v)                                                                  \
    do {                                                                                          \
        if ((c)->fold && (int)INTO_##name != (int)TERM_##name)                                    \
            (c)->t[INTO_##name * (c)->tstride] += (v);                                            \
        else                                                                                      \
            (c)->t[TERM_##name * (c)->tstride] = (v);                                             \
    } while (0)
#define PAIR_PUT_I(c, name, v) PAIR_PUT_(ti, c, name, v)
#define PAIR_PUT_J(c, name, v) PAIR_PUT_(tj, c, name, v)

/* the work of a force in the energy equation, for i and for j */
struct pair_work {
    sph_real i, j;
};

#endif
