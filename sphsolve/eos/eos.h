/* The equation-of-state axis: p and c from the density and the thermal
 * energy, one header per member of SPH_EOS_LIST (sph_axes.h),
 * eos_<name>(k, rho, e, &p, &c). */
#ifndef SPH_EOS_H
#define SPH_EOS_H

#include "eos_ideal_gas.h"
#include "eos_morris.h"
#include "eos_tait.h"

/* p and c of equation of state eos (a constant where the caller wants
 * the choice folded away) */
SPH_PAIR_FN void eos_eval_of(const struct sph_params *k, const int eos, sph_real rho, sph_real te,
                             sph_real *p, sph_real *cs)
{
#define EOS_CALL(NAME, name)                                                                      \
    name(k, rho, te, p, cs);                                                                      \
    return;
#define EOS_CASE(NAME, name) EOS_CALL(NAME, eos_##name)
    switch (eos) {
        SPH_EOS_LIST(SPH_OPTION_CASE, EOS_CASE)
    }
#undef EOS_CASE
#undef EOS_CALL
    eos_tait(k, rho, te, p, cs);
}

static inline void eos_eval(const struct sph_run *run, sph_real rho, sph_real te, sph_real *p,
                            sph_real *cs)
{
    eos_eval_of(&run->par, SPH_OPT(run, eos), rho, te, p, cs);
}

/* p and c of particles [lo, hi): the equation of state chosen once, the
 * loop over the particles vectorised (the same operations per particle as
 * eos_particle) */
static inline void eos_range(struct sph_run *run, size_t lo, size_t hi)
{
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
#define EOS_RANGE(NAME, name)                                                                     \
    _Pragma("omp simd") for (size_t i = lo; i < hi; i++)                                          \
        eos_##name(k, p->rho[i], p->te[i], &p->p[i], &p->cs[i]);
    switch (SPH_OPT(run, eos)) {
        SPH_EOS_LIST(SPH_OPTION_CASE, EOS_RANGE)
    }
#undef EOS_RANGE
}

/* Refreshes p and c of particle i from its density and thermal energy. */
static inline void eos_particle(struct sph_run *run, size_t i)
{
    eos_eval(run, run->p.rho[i], run->p.te[i], &run->p.p[i], &run->p.cs[i]);
}

#endif
