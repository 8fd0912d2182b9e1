#include "shifting.h"

#include "../parallel.h"

static inline void shift_filter_pair(struct sph_run *run, int i, int j, sph_pos drx,
                                     SPH_3D(sph_pos dry,) sph_pos drz, sph_real wab, sph_real frx,
                                     SPH_3D(sph_real fry,) sph_real frz)
{
    (void)wab;
    shifting_pair(&run->p, i, j, (sph_real)drx, SPH_3D((sph_real)dry,) (sph_real)drz, frx,
                  SPH_3D(fry,) frz);
}

#define FILTER_WITH_GRAD
#define FILTER_ALL_PAIRS
#define FILTER_SWEEP sweep_shift
#define FILTER_PAIR shift_filter_pair
#include "../filter/filter_batch.h"
#undef FILTER_SWEEP
#undef FILTER_PAIR
#undef FILTER_ALL_PAIRS
#undef FILTER_WITH_GRAD

void shifting_apply(struct sph_run *run, sph_real dt)
{
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < p->n; i++) {
        p->shift_cx[i] = p->shift_cz[i] = p->shift_div[i] = R(0.0);
        SPH_3D(p->shift_cy[i] = R(0.0);)
    }
    filter_positions_to_lists(run);
    sweep_shift(run);
    /* the smallest spacing bounds the shift */
    sph_real s = k->dx0 < k->dz0 ? k->dx0 : k->dz0;
    SPH_3D(s = k->dy0 < s ? k->dy0 : s;)
    const sph_real a = k->shift_coeff, h = k->h;
    SPH_PARALLEL_FOR
    for (size_t i = (size_t)k->nb; i < p->n; i++) {
        sph_real d[SPH_DIM];
        shifting_delta(p, i, a, h, dt, s, d);
        p->x[i] += d[0];
        SPH_3D(p->y[i] += d[1];)
        p->z[i] += d[SPH_DIM - 1];
    }
}
