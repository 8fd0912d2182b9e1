/* The pair body of dynamic boundaries (Dalrymple & Knio 2001): boundary
 * particles are full SPH neighbours, so one composition of the per-axis
 * terms serves fluid-fluid and fluid-boundary pairs (SOLVER_SPEC.md §4.4):
 *   dv_i/dt  = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + R f^4 + Pi_ij) grad_i W_ij
 *   drho_i/dt = sum_j m_j v_ij . grad_i W_ij
 *   de_i/dt  = 1/2 sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + R f^4 + Pi_ij) v_ij . grad_i W_ij
 *   XSPH: u_i += sum_j m_j (v_j - v_i) W_ij / rhobar_ij */
#ifndef SPH_PAIR_DYNAMIC_H
#define SPH_PAIR_DYNAMIC_H

#include "../diffusion/density_diffusion.h"
#include "../gradients/gradients_term.h"
#include "../pressure/pressure_term.h"
#include "../rates/rates_term.h"
#include "../viscosity/viscosity.h"

/* what the body reads (X(arg, INPUT, VIEW, how, when): pair_terms.h);
 * `tensile`, `sps`, `grad`, `diff`, `dsph` and `ddwalls` are the run's (PAIR_WHEN_DECLARE) */
#define PAIR_DYNAMIC_INPUTS(X, a)                                                                 \
    X(a, DUX, U, SUB, 1)                                                                          \
    SPH_3D(X(a, DUY, V, SUB, 1))                                                                  \
    X(a, DUZ, W, SUB, 1)                                                                          \
    X(a, RHO_SUM, RHO, ADD, 1)                                                                    \
    X(a, CS_SUM, CS, ADD, sound)                                                                  \
    X(a, PR_SUM, PR, ADD, 1)                                                                      \
    X(a, TENSILE, TR, ADD, tensile)                                                               \
    X(a, MI, M, I, 1)                                                                             \
    X(a, MJ, M, J, 1)                                                                             \
    X(a, TXX_SUM, TXX, ADD, sps)                                                                  \
    X(a, TXZ_SUM, TXZ, ADD, sps)                                                                  \
    X(a, TZZ_SUM, TZZ, ADD, sps)                                                                  \
    X(a, VI, PVOL, I, grad)                                                                       \
    X(a, VJ, PVOL, J, grad)                                                                       \
    X(a, DRHO, RHO, SUB, diff)                                                                    \
    X(a, DGX_SUM, DGX, ADD, dsph)                                                                 \
    SPH_3D(X(a, DGY_SUM, DGY, ADD, dsph))                                                         \
    X(a, DGZ_SUM, DGZ, ADD, dsph)                                                                 \
    X(a, DDI_I, DDI, I, ddwalls)                                                                  \
    X(a, DDI_J, DDI, J, ddwalls)

/* v.r/(r^2 + eta^2) of a receding pair for the time step (0 for
 * approaching pairs: they cannot raise the maximum, which starts at 0) */
SPH_PAIR_FN sph_real pair_receding_rate(const struct sph_params *k, sph_pos drx,
                                        SPH_3D(sph_pos dry,) sph_pos drz, sph_real rr2,
                                        sph_real dux, SPH_3D(sph_real duy,) sph_real duz)
{
    const sph_real dot = (sph_real)(drx * dux SPH_3D(+dry * duy) + drz * duz);
    const sph_real vdt = dot / (rr2 + k->eta2);
    return dot > 0 ? vdt : R(0.0);
}

/* All terms of one pair; returns its pair_receding_rate. diffusion: 1
 * with density diffusion (the member is in k's constants) */
SPH_PAIR_FN sph_real pair_dynamic_terms(const struct sph_params *k, int tensile, int viscosity,
                                        int diffusion, const struct pair_geom *g,
                                        struct pair_io *c)
{
    const sph_real p_v = pressure_term(k, tensile, g, c);
    if (viscosity_needs_gradients(viscosity))
        gradients_term(g, c);
    const struct pair_work visc = viscosity_term(k, viscosity, g, c);
    rates_term(g, c, p_v, visc);
    if (diffusion)
        density_diffusion_term(k, g, c);
    return pair_receding_rate(k, g->drx, SPH_3D(g->dry,) g->drz, g->rr2, PAIR_IN(c, DUX),
                              SPH_3D(PAIR_IN(c, DUY),) PAIR_IN(c, DUZ));
}

#endif
