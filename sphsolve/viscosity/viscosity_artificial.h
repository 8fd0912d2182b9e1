/* Artificial viscosity (Monaghan 1992): for approaching pairs
 * Pi = -alpha cbar mu / rhobar with mu = h (v.r)/(r^2 + eta^2); 0 for
 * receding pairs (SOLVER_SPEC.md §4.5). Returns Pi; the pair code applies it
 * to the momentum and energy equations. */
#ifndef SPH_VISCOSITY_ARTIFICIAL_H
#define SPH_VISCOSITY_ARTIFICIAL_H

#include "../run.h"

SPH_PAIR_FN sph_real viscosity_artificial(const struct sph_params *k, sph_real dot,
                                            sph_real rr2, sph_real cbar, sph_real robar)
{
    if (dot <= R(0.0)) {
        sph_real amubar = k->h * dot / (rr2 + k->eta2);
        return -(k->viscos_val * cbar * amubar / robar);
    }
    return R(0.0);
}

#endif
