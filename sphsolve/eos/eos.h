/* Equation of state selector: p and c from the density (and thermal
 * energy, for the variants that use it). Only Tait is implemented. */
#ifndef SPH_EOS_H
#define SPH_EOS_H

#include "eos_tait.h"

static inline void eos_eval(const struct sph_run *run, sph_real rho, sph_real te, sph_real *p,
                            sph_real *cs)
{
    (void)te;
    (void)run->opt;
    eos_tait(&run->par, rho, p, cs);
}

/* Refreshes p and c of particle i from its density. */
static inline void eos_particle(struct sph_run *run, size_t i)
{
    eos_eval(run, run->p.rho[i], run->p.te[i], &run->p.p[i], &run->p.cs[i]);
}

#endif
