#include "vorticity.h"

#include "../parallel.h"

static inline void vorticity_pair(struct sph_run *run, int i, int j, sph_pos drx, sph_pos drz,
                                  sph_real wab, sph_real frx, sph_real frz)
{
    struct sph_particles *p = &run->p;
    (void)drx;
    (void)drz;
    (void)wab;
    /* fluid neighbours only (the legacy-exact sweep passes every pair) */
    if (i < run->par.nb || j < run->par.nb)
        return;
    const sph_real dux = p->u[i] - p->u[j], duz = p->w[i] - p->w[j];
    const sph_real mj_rhoi = p->m[j] / p->rho[i], mi_rhoj = p->m[i] / p->rho[j];
    p->curl_a[i] = p->curl_a[i] + duz * frx * mj_rhoi;
    p->curl_b[i] = p->curl_b[i] + dux * frz * mj_rhoi;
    p->curl_a[j] = p->curl_a[j] + duz * frx * mi_rhoj;
    p->curl_b[j] = p->curl_b[j] + dux * frz * mi_rhoj;
}

#define FILTER_WITH_GRAD
#define FILTER_SWEEP sweep_vorticity
#define FILTER_PAIR vorticity_pair
#include "../filter/filter_batch.h"
#undef FILTER_SWEEP
#undef FILTER_PAIR
#undef FILTER_WITH_GRAD

void vorticity_sweep(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    SPH_PARALLEL_FOR
    for (size_t i = 0; i < p->n; i++)
        p->curl_a[i] = p->curl_b[i] = 0;
    filter_positions_to_lists(run);
    sweep_vorticity(run);
}
