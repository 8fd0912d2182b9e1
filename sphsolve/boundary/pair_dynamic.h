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

/* particle i's sums, kept in registers over a run of its pairs */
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

/* The terms one pair adds to one particle's sums: the pressure and the
 * viscous parts of the acceleration are added one after the other, as the
 * legacy does (merging them would change the rounding). */
enum {
    TERM_AX_P, /* m_other (P_i/rho_i^2 + P_j/rho_j^2 [+ tensile]) frx */
    TERM_AZ_P,
    TERM_AX_V, /* m_other Pi_ij frx */
    TERM_AZ_V,
    TERM_TE,   /* m_other (P + Pi) v_ij . grad W / 2 */
    TERM_RHO,  /* m_other v_ij . grad W */
    TERM_UX,   /* XSPH: (u_i - u_j) m_other W / rhobar */
    TERM_WX,
    PAIR_TERMS
};

/* What pass 1 needs of the two particles of a pair, gathered once per
 * pair (pair_dynamic_gather) so that pass 1 reads consecutive memory. */
enum {
    IN_DUX,     /* u_i - u_j */
    IN_DUZ,     /* w_i - w_j */
    IN_RHO_SUM, /* rho_i + rho_j */
    IN_CS_SUM,  /* c_i + c_j */
    IN_PR_SUM,  /* P_i/rho_i^2 + P_j/rho_j^2 */
    IN_TENSILE, /* R_i + R_j of the tensile correction (kernels that use it) */
    IN_MI,
    IN_MJ,
    PAIR_INPUTS
};

/* Monaghan (2000) tensile correction: R_i = 0.01 P_i/rho_i^2 under
 * positive pressure, 0.2 |P_i|/rho_i^2 under negative pressure */
SPH_PAIR_FN sph_real tensile_r(const struct sph_particles *p, int i)
{
    return p->p[i] > 0 ? R(0.01) * p->pr[i] : R(0.2) * r_fabs(p->pr[i]);
}

/* Pass 1a: pair (i, j)'s inputs to in[IN_* x stride]. tensile is the
 * kernel's run->par.tensile, passed as a constant. */
SPH_PAIR_FN void pair_dynamic_gather(const struct sph_particles *p, int tensile, int i, int j,
                                     sph_real *in, int stride)
{
    in[IN_DUX * stride] = p->u[i] - p->u[j];
    in[IN_DUZ * stride] = p->w[i] - p->w[j];
    in[IN_RHO_SUM * stride] = p->rho[i] + p->rho[j];
    in[IN_CS_SUM * stride] = p->cs[i] + p->cs[j];
    in[IN_PR_SUM * stride] = p->pr[i] + p->pr[j];
    in[IN_TENSILE * stride] = tensile ? tensile_r(p, i) + tensile_r(p, j) : R(0.0);
    in[IN_MI * stride] = p->m[i];
    in[IN_MJ * stride] = p->m[j];
}

/* Pass 1b: everything about a pair that does not depend on the sums, from
 * its separation, its kernel values (wab, frx, frz) and its inputs. Pure
 * arithmetic: the batch runs it vectorised. Writes i's terms to
 * ti[TERM_* x stride] and j's to tj[TERM_* x stride]; returns
 * v.r/(r^2 + eta^2) of a receding pair for the time step (0 for
 * approaching pairs: they cannot raise the maximum, which starts at 0). */
SPH_PAIR_FN sph_real pair_dynamic_terms(const struct sph_params *k, int tensile, sph_pos drx,
                                        sph_pos drz, sph_real rr2, sph_real wab, sph_real frx,
                                        sph_real frz, const sph_real *in, sph_real *ti,
                                        sph_real *tj, int stride)
{
    const sph_real dux = in[IN_DUX * stride], duz = in[IN_DUZ * stride];
    const sph_real mi = in[IN_MI * stride], mj = in[IN_MJ * stride];
    const sph_real robar = R(0.5) * in[IN_RHO_SUM * stride];
    const sph_real one_over_rhobar = R(2.0) / in[IN_RHO_SUM * stride];
    const sph_real cbar = R(0.5) * in[IN_CS_SUM * stride];
    const sph_real dot = (sph_real)(drx * dux + drz * duz);

    sph_real p_v = in[IN_PR_SUM * stride];
    if (tensile) {
        /* R (W/W(dp))^4 */
        sph_real fab = wab * k->od_wdeltap;
        fab = fab * fab;
        fab = fab * fab;
        p_v = p_v + in[IN_TENSILE * stride] * fab;
    }
    ti[TERM_AX_P * stride] = mj * p_v * frx;
    ti[TERM_AZ_P * stride] = mj * p_v * frz;
    tj[TERM_AX_P * stride] = mi * p_v * frx;
    tj[TERM_AZ_P * stride] = mi * p_v * frz;

    const sph_real pi_visc = viscosity_artificial(k, dot, rr2, cbar, robar);
    ti[TERM_AX_V * stride] = mj * pi_visc * frx;
    ti[TERM_AZ_V * stride] = mj * pi_visc * frz;
    tj[TERM_AX_V * stride] = mi * pi_visc * frx;
    tj[TERM_AZ_V * stride] = mi * pi_visc * frz;

    const sph_real vgrad = frx * dux + frz * duz;
    const sph_real term2 = R(0.5) * pi_visc * vgrad;
    const sph_real term1 = R(0.5) * p_v * vgrad;
    ti[TERM_TE * stride] = mj * (term1 + term2);
    tj[TERM_TE * stride] = mi * (term1 + term2);

    const sph_real dot2 = dux * frx + duz * frz;
    ti[TERM_RHO * stride] = mj * dot2;
    tj[TERM_RHO * stride] = mi * dot2;

    const sph_real sj = mj * wab * one_over_rhobar;
    ti[TERM_UX * stride] = dux * sj;
    ti[TERM_WX * stride] = duz * sj;
    const sph_real si = mi * wab * one_over_rhobar;
    tj[TERM_UX * stride] = dux * si;
    tj[TERM_WX * stride] = duz * si;

    const sph_real vdt = dot / (rr2 + k->eta2);
    return dot > 0 ? vdt : R(0.0);
}

/* Pass 2: the terms of a pair added to i's sums (in *ai) ... */
SPH_PAIR_FN void pair_dynamic_add_i(struct pair_acc *ai, const sph_real *ti, int stride)
{
    ai->ax = ai->ax - ti[TERM_AX_P * stride];
    ai->az = ai->az - ti[TERM_AZ_P * stride];
    ai->ax = ai->ax - ti[TERM_AX_V * stride];
    ai->az = ai->az - ti[TERM_AZ_V * stride];
    ai->ate = ai->ate + ti[TERM_TE * stride];
    ai->ar = ai->ar + ti[TERM_RHO * stride];
    ai->ux = ai->ux - ti[TERM_UX * stride];
    ai->wx = ai->wx - ti[TERM_WX * stride];
}

/* ... and to j's sums, in memory */
SPH_PAIR_FN void pair_dynamic_add_j(struct sph_particles *p, int j, const sph_real *tj, int stride)
{
    p->ax[j] = p->ax[j] + tj[TERM_AX_P * stride] + tj[TERM_AX_V * stride];
    p->az[j] = p->az[j] + tj[TERM_AZ_P * stride] + tj[TERM_AZ_V * stride];
    p->ate[j] = p->ate[j] + tj[TERM_TE * stride];
    p->ar[j] = p->ar[j] + tj[TERM_RHO * stride];
    p->ux[j] = p->ux[j] + tj[TERM_UX * stride];
    p->wx[j] = p->wx[j] + tj[TERM_WX * stride];
}

#endif
