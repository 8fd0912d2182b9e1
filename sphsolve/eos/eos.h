/* The equation-of-state axis: p and c from the density and the thermal
 * energy, one header per member of SPH_EOS_LIST (sph_axes.h),
 * eos_<name>(k, rho, e, &p, &c). */
#ifndef SPH_EOS_H
#define SPH_EOS_H

#include "eos_ideal_gas.h"
#include "eos_morris.h"
#include "eos_tait.h"

static inline void eos_eval(const struct sph_run *run, sph_real rho, sph_real te, sph_real *p,
                            sph_real *cs)
{
#define EOS_CALL(NAME, name)                                                                      \
    name(&run->par, rho, te, p, cs);                                                              \
    return;
#define EOS_CASE(NAME, name) EOS_CALL(NAME, eos_##name)
    switch (SPH_OPT(run, eos)) {
        SPH_EOS_LIST(SPH_OPTION_CASE, EOS_CASE)
    }
#undef EOS_CASE
#undef EOS_CALL
    eos_tait(&run->par, rho, te, p, cs);
}

/* Refreshes p and c of particle i from its density and thermal energy. */
static inline void eos_particle(struct sph_run *run, size_t i)
{
    eos_eval(run, run->p.rho[i], run->p.te[i], &run->p.p[i], &run->p.cs[i]);
}

#endif
