/* Laminar viscosity with the sub-particle-scale (Smagorinsky) turbulence
 * stresses (Gotoh et al. 2001; Dalrymple & Rogers 2006; SOLVER_SPEC.md
 * §4.5): the laminar term plus
 *   dv_i/dt += sum_j m_j (tau_i/rho_i + tau_j/rho_j) . grad_i W
 * and its work -1/2 v_ij . ((tau_i/rho_i + tau_j/rho_j) . grad_i W) in the
 * energy equation. The stresses come from the previous sweep's velocity
 * gradients (viscosity/sps_stress.c). The stress force is its own
 * accumulation, before the laminar one, as the legacy adds them. */
#ifndef SPH_VISCOSITY_LAMINAR_SPS_H
#define SPH_VISCOSITY_LAMINAR_SPS_H

#include "viscosity_laminar.h"

SPH_PAIR_FN struct pair_work viscosity_laminar_sps_term(const struct sph_params *k,
                                                        const struct pair_geom *g,
                                                        struct pair_io *c)
{
    const sph_real txx = PAIR_IN(c, TXX_SUM), txz = PAIR_IN(c, TXZ_SUM);
    const sph_real tzz = PAIR_IN(c, TZZ_SUM);
    const sph_real sxi = txx * g->frx + txz * g->frz, szi = txz * g->frx + tzz * g->frz;
    const sph_real sxj = txx * g->frxj + txz * g->frzj, szj = txz * g->frxj + tzz * g->frzj;
    const sph_real mi = PAIR_IN(c, MI), mj = PAIR_IN(c, MJ);
    /* negated: i's accumulation subtracts (pair_terms.h) */
    PAIR_PUT_I(c, AX_S, -(mj * sxi));
    PAIR_PUT_I(c, AZ_S, -(mj * szi));
    PAIR_PUT_J(c, AX_S, -(mi * sxj));
    PAIR_PUT_J(c, AZ_S, -(mi * szj));
    const struct pair_work lam = viscosity_laminar_term(k, g, c);
    const sph_real dux = PAIR_IN(c, DUX), duz = PAIR_IN(c, DUZ);
    return (struct pair_work){lam.i - R(0.5) * (dux * sxi + duz * szi),
                              lam.j - R(0.5) * (dux * sxj + duz * szj)};
}

#endif
