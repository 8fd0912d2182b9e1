/* MLS density filter (SOLVER_SPEC.md §6.2): per fluid particle the moment
 * matrix A = sum_j V_j W_ij [1, x_ij, z_ij]^T [1, x_ij, z_ij] (with the
 * self term), beta = A^-1 e_1, and rho_i = sum_j m_j (beta0 + beta1 . x_ij)
 * W_ij, which reproduces linear density fields exactly. A is inverted by
 * the legacy's unpivoted Crout LU, singular cases fall back to Shepard. */
#include "../eos/eos.h"
#include "../kernel/kernel.h"
#include "../parallel.h"
#include "filter.h"

/* Scratch in arrays that are dead between steps (run.h): the six moments
 * A11 A12 A13 A22 A23 A33, beta0/1x/1z and the corrected density sum. */
struct mls_scratch {
    sph_real *a11, *a12, *a13, *a22, *a23, *a33;
    sph_real *beta0, *beta1x, *beta1z;
    sph_real *rho_sum;
};

static struct mls_scratch scratch_of(struct sph_particles *p)
{
    return (struct mls_scratch){p->ax, p->az, p->ar, p->ate, p->ux, p->wx,
                                p->pr, p->uo, p->wo, p->rhoo};
}

static inline void mls_moments_pair(struct sph_run *run, int i, int j, sph_pos drx, sph_pos drz,
                                    sph_real wab)
{
    struct sph_particles *p = &run->p;
    if (i < run->par.nb || j < run->par.nb)
        return;
    const sph_real vj = p->pvol[j], vi = p->pvol[i];
    const struct mls_scratch s = scratch_of(p);
    s.a11[i] = s.a11[i] + wab * vj;
    s.a12[i] = (sph_real)(s.a12[i] + drx * wab * vj);
    s.a13[i] = (sph_real)(s.a13[i] + drz * wab * vj);
    s.a22[i] = (sph_real)(s.a22[i] + drx * drx * wab * vj);
    s.a23[i] = (sph_real)(s.a23[i] + drx * drz * wab * vj);
    s.a33[i] = (sph_real)(s.a33[i] + drz * drz * wab * vj);
    s.a11[j] = s.a11[j] + wab * vi;
    s.a12[j] = (sph_real)(s.a12[j] - drx * wab * vi);
    s.a13[j] = (sph_real)(s.a13[j] - drz * wab * vi);
    s.a22[j] = (sph_real)(s.a22[j] + drx * drx * wab * vi);
    s.a23[j] = (sph_real)(s.a23[j] + drx * drz * wab * vi);
    s.a33[j] = (sph_real)(s.a33[j] + drz * drz * wab * vi);
}

static inline void mls_density_pair(struct sph_run *run, int i, int j, sph_pos drx, sph_pos drz,
                                    sph_real wab)
{
    struct sph_particles *p = &run->p;
    if (i < run->par.nb || j < run->par.nb)
        return;
    const struct mls_scratch s = scratch_of(p);
    const sph_real wi = (sph_real)((s.beta0[i] + s.beta1x[i] * drx + s.beta1z[i] * drz) * wab);
    const sph_real wj = (sph_real)((s.beta0[j] - s.beta1x[j] * drx - s.beta1z[j] * drz) * wab);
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
static int lu_decompose(const sph_real a[3][3], sph_real lu[3][3])
{
    sph_real amax = R(0.0), rowmin = R(10.0e8);
    for (int i = 0; i < 3; i++) {
        sph_real row = R(0.0);
        for (int j = 0; j < 3; j++) {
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
    sph_real l[3][3] = {{0}}, u[3][3] = {{0}};
    for (int i = 0; i < 3; i++)
        l[i][0] = a[i][0];
    for (int j = 0; j < 3; j++)
        u[0][j] = a[0][j] / l[0][0];
    for (int j = 1; j < 3; j++) {
        for (int i = j; i < 3; i++) {
            sph_real s = R(0.0);
            for (int k = 0; k < j; k++)
                s = s + l[i][k] * u[k][j];
            l[i][j] = a[i][j] - s;
        }
        u[j][j] = R(1.0);
        for (int i = j + 1; i < 3; i++) {
            sph_real s = R(0.0);
            for (int k = 0; k < j; k++)
                s = s + l[j][k] * u[k][i];
            u[j][i] = (a[j][i] - s) / l[j][j];
        }
    }
    sph_real dmin = R(1.0e8), dmax = -R(1.0e8);
    for (int i = 0; i < 3; i++) {
        if (l[i][i] > dmax)
            dmax = l[i][i];
        if (l[i][i] < dmin)
            dmin = l[i][i];
    }
    if (r_fabs(dmin) < R(1E-14) * r_fabs(dmax))
        return 1;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            lu[i][j] = j > i ? u[i][j] : l[i][j];
    return 0;
}

/* solves (LU) x = b by forward and back substitution */
static void lu_solve(const sph_real lu[3][3], const sph_real b[3], sph_real x[3])
{
    sph_real y[3];
    y[0] = b[0] / lu[0][0];
    for (int i = 1; i < 3; i++) {
        sph_real s = R(0.0);
        for (int j = 0; j < i; j++)
            s = s + lu[i][j] * y[j];
        y[i] = (b[i] - s) / lu[i][i];
    }
    x[2] = y[2];
    for (int i = 1; i >= 0; i--) {
        sph_real s = R(0.0);
        for (int j = i + 1; j < 3; j++)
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
        s.a11[i] = s.a12[i] = s.a13[i] = s.a22[i] = s.a23[i] = s.a33[i] = 0;
    }
    filter_positions_to_lists(run);
    sweep_mls_moments(run);
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        s.a11[i] = s.a11[i] + adh * p->m[i] / p->rho[i];
        const sph_real a[3][3] = {{s.a11[i], s.a12[i], s.a13[i]},
                                  {s.a12[i], s.a22[i], s.a23[i]},
                                  {s.a13[i], s.a23[i], s.a33[i]}};
        sph_real lu[3][3];
        if (lu_decompose(a, lu)) {
            s.beta0[i] = R(1.0) / s.a11[i];
            s.beta1x[i] = 0;
            s.beta1z[i] = 0;
        } else {
            const sph_real e1[3] = {R(1.0), R(0.0), R(0.0)};
            sph_real col[3];
            lu_solve(lu, e1, col);
            s.beta0[i] = col[0];
            s.beta1x[i] = col[1];
            s.beta1z[i] = col[2];
        }
    }
    sweep_mls_density(run);
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        s.rho_sum[i] = s.rho_sum[i] + s.beta0[i] * adh * p->m[i];
        p->rho[i] = s.rho_sum[i];
        eos_particle(run, i);
    }
}
