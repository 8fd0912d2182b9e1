#include "density_gradient.h"

#include "../parallel.h"

static inline void dsph_filter_pair(struct sph_run *run, int i, int j, sph_pos drx,
                                    SPH_3D(sph_pos dry,) sph_pos drz, sph_real wab, sph_real frx,
                                    SPH_3D(sph_real fry,) sph_real frz)
{
    (void)wab;
    dsph_pair(&run->p, i, j, (sph_real)drx, SPH_3D((sph_real)dry,) (sph_real)drz, frx,
              SPH_3D(fry,) frz);
}

#define FILTER_WITH_GRAD
#define FILTER_SWEEP sweep_dsph
#define FILTER_PAIR dsph_filter_pair
#include "../filter/filter_batch.h"
#undef FILTER_SWEEP
#undef FILTER_PAIR
#undef FILTER_WITH_GRAD

void density_gradient(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < p->n; i++) {
        p->dsph_xx[i] = p->dsph_xz[i] = p->dsph_zz[i] = R(0.0);
        SPH_3D(p->dsph_xy[i] = p->dsph_yy[i] = p->dsph_yz[i] = p->dsph_gy[i] = R(0.0);)
        p->dsph_gx[i] = p->dsph_gz[i] = R(0.0);
    }
    filter_positions_to_lists(run);
    sweep_dsph(run);
    const size_t nb = (size_t)run->par.nb;
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++)
        dsph_finish(p, i);
}
