/* The pair interaction with dynamic boundaries (Dalrymple & Knio 2001):
 * boundary particles are full SPH neighbours, so one body serves
 * fluid-fluid and fluid-boundary pairs (SOLVER_SPEC.md §4.4):
 *   dv_i/dt  = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + R f^4 + Pi_ij) grad_i W_ij
 *   drho_i/dt = sum_j m_j v_ij . grad_i W_ij
 *   de_i/dt  = 1/2 sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + R f^4 + Pi_ij) v_ij . grad_i W_ij
 *   XSPH: u_i += sum_j m_j (v_j - v_i) W_ij / rhobar_ij
 * Each accumulation is its own statement, in the legacy order: merging them
 * would change the rounding. (frx, frz) = grad_i W_ij. */
#ifndef SPH_PAIR_DYNAMIC_H
#define SPH_PAIR_DYNAMIC_H

#include "../run.h"
#include "../viscosity/viscosity_artificial.h"

/* Monaghan (2000) tensile-instability term R (W/W(dp))^4 */
SPH_PAIR_FN sph_real tensile_term(const struct sph_run *run, int i, int j, sph_real wab)
{
    const struct sph_particles *p = &run->p;
    sph_real fab = wab * run->par.od_wdeltap;
    fab = fab * fab;
    fab = fab * fab;
    sph_real ra = p->p[i] > 0 ? R(0.01) * p->pr[i] : R(0.2) * r_fabs(p->pr[i]);
    sph_real rb = p->p[j] > 0 ? R(0.01) * p->pr[j] : R(0.2) * r_fabs(p->pr[j]);
    return (ra + rb) * fab;
}

/* particle i's sums, kept in registers over a row of pairs */
struct pair_acc {
    sph_real ax, az, ar, ate, ux, wx;
};

static inline void pair_acc_load(const struct sph_particles *p, int i, struct pair_acc *a)
{
    *a = (struct pair_acc){p->ax[i], p->az[i], p->ar[i], p->ate[i], p->ux[i], p->wx[i]};
}

static inline void pair_acc_store(struct sph_particles *p, int i, const struct pair_acc *a)
{
    p->ax[i] = a->ax;
    p->az[i] = a->az;
    p->ar[i] = a->ar;
    p->ate[i] = a->ate;
    p->ux[i] = a->ux;
    p->wx[i] = a->wx;
}

/* visc_dt: the running max of v.r/(r^2 + eta^2) for the time step */
SPH_PAIR_FN void pair_dynamic(struct sph_run *run, sph_real *visc_dt, struct pair_acc *ai, int i,
                              int j, sph_pos drx, sph_pos drz, sph_real rr2, sph_real wab,
                              sph_real frx, sph_real frz)
{
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
    sph_real *restrict ax = p->ax, *restrict az = p->az;
    const sph_real *m = p->m;

    const sph_real dux = p->u[i] - p->u[j];
    const sph_real duz = p->w[i] - p->w[j];
    const sph_real robar = R(0.5) * (p->rho[i] + p->rho[j]);
    const sph_real one_over_rhobar = R(2.0) / (p->rho[i] + p->rho[j]);
    const sph_real cbar = R(0.5) * (p->cs[i] + p->cs[j]);
    const sph_real dot = (sph_real)(drx * dux + drz * duz);

    /* approaching pairs (dot <= 0) cannot raise the maximum, which starts
     * at 0: the division is skipped, the result is the same */
    if (dot > 0)
        *visc_dt = r_max(dot / (rr2 + k->eta2), *visc_dt);

    sph_real p_v = p->pr[i] + p->pr[j];
    if (k->tensile)
        p_v = p_v + tensile_term(run, i, j, wab);

    ai->ax = ai->ax - m[j] * p_v * frx;
    ai->az = ai->az - m[j] * p_v * frz;
    ax[j] = ax[j] + m[i] * p_v * frx;
    az[j] = az[j] + m[i] * p_v * frz;

    const sph_real pi_visc = viscosity_artificial(k, dot, rr2, cbar, robar);
    ai->ax = ai->ax - m[j] * pi_visc * frx;
    ai->az = ai->az - m[j] * pi_visc * frz;
    ax[j] = ax[j] + m[i] * pi_visc * frx;
    az[j] = az[j] + m[i] * pi_visc * frz;

    const sph_real vgrad = frx * dux + frz * duz;
    const sph_real term2 = R(0.5) * pi_visc * vgrad;
    const sph_real term1 = R(0.5) * p_v * vgrad;
    ai->ate = ai->ate + m[j] * (term1 + term2);
    p->ate[j] = p->ate[j] + m[i] * (term1 + term2);

    const sph_real dot2 = dux * frx + duz * frz;
    ai->ar = ai->ar + m[j] * dot2;
    p->ar[j] = p->ar[j] + m[i] * dot2;

    const sph_real sj = m[j] * wab * one_over_rhobar;
    ai->ux = ai->ux - dux * sj;
    ai->wx = ai->wx - duz * sj;
    const sph_real si = m[i] * wab * one_over_rhobar;
    p->ux[j] = p->ux[j] + dux * si;
    p->wx[j] = p->wx[j] + duz * si;
}

#endif
