/* Ideal gas: p = (gamma - 1) rho e, c = sqrt(gamma p / rho), e the
 * specific thermal energy (SOLVER_SPEC.md §5.2). A case that starts cold
 * (e = 0, as every legacy run does) starts without pressure. */
#ifndef SPH_EOS_IDEAL_GAS_H
#define SPH_EOS_IDEAL_GAS_H

#include "../run.h"

static inline void eos_ideal_gas(const struct sph_params *k, sph_real rho, sph_real te,
                                 sph_real *p, sph_real *cs)
{
    *p = rho * (k->gamma - R(1.)) * te;
    *cs = r_sqrt(k->gamma * *p / rho);
}

#endif
