/* MLS density filter (SOLVER_SPEC.md §6.2): per fluid particle the moment
 * matrix A = sum_j V_j W_ij [1, r_ij]^T [1, r_ij] (with the self term;
 * r_ij = (x, z) in 2D, (x, y, z) in 3D), beta = A^-1 e_1, and
 * rho_i = sum_j m_j (beta0 + beta1 . r_ij) W_ij, which reproduces linear
 * density fields exactly. A is inverted by the legacy's unpivoted Crout
 * LU, singular cases fall back to Shepard. */
#include <math.h>

#include "../eos/eos.h"
#include "../kernel/kernel.h"
#include "../parallel.h"
#include "filter.h"

/* the matrix order and its upper triangle's count */
#define MLS_N (SPH_DIM + 1)
#define MLS_M (MLS_N * (MLS_N + 1) / 2)

/* Scratch in arrays that are dead between steps (run.h): the moments of
 * the upper triangle row by row (2D: A11 A12 A13 A22 A23 A33), beta0 and
 * beta1 per axis, and the corrected density sum. */
struct mls_scratch {
    sph_real *a[MLS_M];
    sph_real *beta[MLS_N];
    sph_real *rho_sum;
};

static struct mls_scratch scratch_of(struct sph_particles *p)
{
#if SPH_DIM == 3
    return (struct mls_scratch){{p->ax, p->ay, p->az, p->ar, p->ate, p->ux, p->vx, p->wx, p->pr,
                                 p->uo},
                                {p->vo, p->wo, p->rhoo, p->teo},
                                p->yo};
#else
    return (struct mls_scratch){{p->ax, p->az, p->ar, p->ate, p->ux, p->wx},
                                {p->pr, p->uo, p->wo},
                                p->rhoo};
#endif
}

/* the index of moment (r, c), r <= c, in the upper triangle */
static inline int mls_at(int r, int c) { return r * MLS_N - r * (r - 1) / 2 + (c - r); }

static inline void mls_moments_pair(struct sph_run *run, int i, int j, sph_pos drx,
                                    SPH_3D(sph_pos dry,) sph_pos drz, sph_real wab)
{
    struct sph_particles *p = &run->p;
    if (i < run->par.nb || j < run->par.nb)
        return;
    const sph_real vj = p->pvol[j], vi = p->pvol[i];
    const struct mls_scratch s = scratch_of(p);
    const sph_pos d[MLS_N] = {0, drx, SPH_3D(dry, ) drz};
    sph_real *const *a = s.a;
    a[0][i] = a[0][i] + wab * vj;
    for (int c = 1; c < MLS_N; c++)
        a[c][i] = (sph_real)(a[c][i] + d[c] * wab * vj);
    for (int r = 1; r < MLS_N; r++)
        for (int c = r; c < MLS_N; c++)
            a[mls_at(r, c)][i] = (sph_real)(a[mls_at(r, c)][i] + d[r] * d[c] * wab * vj);
    a[0][j] = a[0][j] + wab * vi;
    for (int c = 1; c < MLS_N; c++)
        a[c][j] = (sph_real)(a[c][j] - d[c] * wab * vi);
    for (int r = 1; r < MLS_N; r++)
        for (int c = r; c < MLS_N; c++)
            a[mls_at(r, c)][j] = (sph_real)(a[mls_at(r, c)][j] + d[r] * d[c] * wab * vi);
}

static inline void mls_density_pair(struct sph_run *run, int i, int j, sph_pos drx,
                                    SPH_3D(sph_pos dry,) sph_pos drz, sph_real wab)
{
    struct sph_particles *p = &run->p;
    if (i < run->par.nb || j < run->par.nb)
        return;
    const struct mls_scratch s = scratch_of(p);
    const sph_pos d[MLS_N] = {0, drx, SPH_3D(dry, ) drz};
    /* beta0 + beta1 . r, term by term (in position precision) */
    sph_pos si = s.beta[0][i], sj = s.beta[0][j];
    for (int c = 1; c < MLS_N; c++) {
        si = si + s.beta[c][i] * d[c];
        sj = sj - s.beta[c][j] * d[c];
    }
    const sph_real wi = (sph_real)(si * wab);
    const sph_real wj = (sph_real)(sj * wab);
    s.rho_sum[i] = s.rho_sum[i] + p->m[j] * wi;
    s.rho_sum[j] = s.rho_sum[j] + p->m[i] * wj;
}

#define FILTER_SWEEP sweep_mls_moments
#define FILTER_PAIR mls_moments_pair
#include "filter_batch.h"
#undef FILTER_SWEEP
#undef FILTER_PAIR

#define FILTER_SWEEP sweep_mls_density
#define FILTER_PAIR mls_density_pair
#include "filter_batch.h"
#undef FILTER_SWEEP
#undef FILTER_PAIR

/* Crout LU without pivoting (unit upper triangle), with the legacy's
 * singularity tests. lu holds U above the diagonal and L on and below it.
 * Returns 1 when the matrix is taken as singular. */
static int lu_decompose(const sph_real a[MLS_N][MLS_N], sph_real lu[MLS_N][MLS_N])
{
    sph_real amax = R(0.0), rowmin = R(10.0e8);
    for (int i = 0; i < MLS_N; i++) {
        sph_real row = R(0.0);
        for (int j = 0; j < MLS_N; j++) {
            sph_real t = r_fabs(a[i][j]);
            row = row + t;
            if (t > amax)
                amax = t;
        }
        if (row < rowmin)
            rowmin = row;
    }
    if (amax < R(1.0e-8) || rowmin < R(1.0e-16))
        return 1;
    sph_real l[MLS_N][MLS_N] = {{0}}, u[MLS_N][MLS_N] = {{0}};
    for (int i = 0; i < MLS_N; i++)
        l[i][0] = a[i][0];
    for (int j = 0; j < MLS_N; j++)
        u[0][j] = a[0][j] / l[0][0];
    for (int j = 1; j < MLS_N; j++) {
        for (int i = j; i < MLS_N; i++) {
            sph_real s = R(0.0);
            for (int k = 0; k < j; k++)
                s = s + l[i][k] * u[k][j];
            l[i][j] = a[i][j] - s;
        }
        u[j][j] = R(1.0);
        for (int i = j + 1; i < MLS_N; i++) {
            sph_real s = R(0.0);
            for (int k = 0; k < j; k++)
                s = s + l[j][k] * u[k][i];
            u[j][i] = (a[j][i] - s) / l[j][j];
        }
    }
    sph_real dmin = R(1.0e8), dmax = -R(1.0e8);
    for (int i = 0; i < MLS_N; i++) {
        if (l[i][i] > dmax)
            dmax = l[i][i];
        if (l[i][i] < dmin)
            dmin = l[i][i];
    }
    if (r_fabs(dmin) < R(1E-14) * r_fabs(dmax))
        return 1;
    /* a zero pivot met on the way (no pivoting) leaves infinities and NaNs,
     * which the tests above let through (a NaN compares false): singular
     * too. Where every entry is finite nothing changes. */
    for (int i = 0; i < MLS_N; i++)
        for (int j = 0; j < MLS_N; j++)
            if (!isfinite((double)l[i][j]) || !isfinite((double)u[i][j]))
                return 1;
    for (int i = 0; i < MLS_N; i++)
        for (int j = 0; j < MLS_N; j++)
            lu[i][j] = j > i ? u[i][j] : l[i][j];
    return 0;
}

/* solves (LU) x = b by forward and back substitution */
static void lu_solve(const sph_real lu[MLS_N][MLS_N], const sph_real b[MLS_N], sph_real x[MLS_N])
{
    sph_real y[MLS_N];
    y[0] = b[0] / lu[0][0];
    for (int i = 1; i < MLS_N; i++) {
        sph_real s = R(0.0);
        for (int j = 0; j < i; j++)
            s = s + lu[i][j] * y[j];
        y[i] = (b[i] - s) / lu[i][i];
    }
    x[MLS_N - 1] = y[MLS_N - 1];
    for (int i = MLS_N - 2; i >= 0; i--) {
        sph_real s = R(0.0);
        for (int j = i + 1; j < MLS_N; j++)
            s = s + lu[i][j] * x[j];
        x[i] = y[i] - s;
    }
}

void filter_mls(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const struct mls_scratch s = scratch_of(p);
    const sph_real adh = run->par.adh;
    const size_t nb = (size_t)run->par.nb;
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        p->pvol[i] = p->m[i] / p->rho[i];
        s.rho_sum[i] = 0;
        for (int k = 0; k < MLS_M; k++)
            s.a[k][i] = 0;
    }
    filter_positions_to_lists(run);
    sweep_mls_moments(run);
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        s.a[0][i] = s.a[0][i] + adh * p->m[i] / p->rho[i];
        sph_real a[MLS_N][MLS_N], lu[MLS_N][MLS_N];
        for (int r = 0; r < MLS_N; r++)
            for (int c = r; c < MLS_N; c++)
                a[r][c] = a[c][r] = s.a[mls_at(r, c)][i];
        if (lu_decompose(a, lu)) {
            s.beta[0][i] = R(1.0) / s.a[0][i];
            for (int c = 1; c < MLS_N; c++)
                s.beta[c][i] = 0;
        } else {
            sph_real e1[MLS_N] = {R(1.0)}, col[MLS_N];
            lu_solve(lu, e1, col);
            for (int c = 0; c < MLS_N; c++)
                s.beta[c][i] = col[c];
        }
    }
    sweep_mls_density(run);
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        s.rho_sum[i] = s.rho_sum[i] + s.beta[0][i] * adh * p->m[i];
        p->rho[i] = s.rho_sum[i];
        eos_particle(run, i);
    }
}
