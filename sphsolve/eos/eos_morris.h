/* The linear equation of state SPHysics calls Morris's (Morris et al.
 * 1997): p = c0^2 (rho - rho0), c = c0 (SOLVER_SPEC.md §5.3). The legacy
 * computes c0 for Tait only, so there it runs with c0 = 0: no pressure and
 * no sound speed. The legacy-exact build keeps that; the default build
 * takes c0 = sqrt(gamma B / rho0), as for Tait (params.c). */
#ifndef SPH_EOS_MORRIS_H
#define SPH_EOS_MORRIS_H

#include "../run.h"

static inline void eos_morris(const struct sph_params *k, sph_real rho, sph_real te, sph_real *p,
                              sph_real *cs)
{
    (void)te;
    *cs = k->cs0;
    *p = R(0.0) + k->cs0 * k->cs0 * (rho - k->rho0);
}

#endif
