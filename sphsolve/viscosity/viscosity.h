/* The viscosity axis: one term per member of SPH_VISCOSITY_LIST
 * (sph_axes.h), viscosity_<name>_term, each with the signature of
 * pair/pair_terms.h. The pair bodies call viscosity_term with the option as
 * a constant of their instantiation, so the switch folds away. */
#ifndef SPH_VISCOSITY_H
#define SPH_VISCOSITY_H

#include "viscosity_artificial.h"
#include "viscosity_laminar.h"
#include "viscosity_laminar_sps.h"

/* whether the member reads the CSPH velocity gradients of the sweep */
static inline int viscosity_needs_gradients(int viscosity)
{
    return viscosity == VISCOSITY_LAMINAR_SPS;
}

SPH_PAIR_FN struct pair_work viscosity_term(const struct sph_params *k, int viscosity,
                                            const struct pair_geom *g, struct pair_io *c)
{
#define VISCOSITY_CALL(NAME, name) return viscosity_##name##_term(k, g, c);
    switch (viscosity) {
        SPH_VISCOSITY_LIST(SPH_OPTION_CASE, VISCOSITY_CALL)
    }
#undef VISCOSITY_CALL
    return (struct pair_work){R(0.0), R(0.0)};
}

#endif
