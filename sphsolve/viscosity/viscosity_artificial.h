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
    /* evaluated for every pair, then selected: the pair pass is vectorised
     * and a branch would stop it */
    const sph_real amubar = k->h * dot / (rr2 + k->eta2);
    const sph_real pi = -(k->viscos_val * cbar * amubar / robar);
    return dot <= R(0.0) ? pi : R(0.0);
}

#endif
