/* q = r/h of a pair, for the kernels. The default build multiplies by 1/h
 * (one division fewer per pair in the vectorised terms pass; q may differ
 * from the quotient in its last bit); legacy-exact divides, as the legacy. */
#ifndef SPH_KERNEL_Q_H
#define SPH_KERNEL_Q_H

#include "../run.h"

static inline sph_real kernel_q(const struct sph_params *k, sph_real rad)
{
#if SPH_LEGACY_EXACT
    return rad / k->h;
#else
    return rad * k->one_over_h;
#endif
}

#endif
