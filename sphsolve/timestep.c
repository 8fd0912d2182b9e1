#include "timestep.h"

sph_real timestep_variable(struct sph_run *run)
{
    const struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
    sph_real fa_max = -1000, cs_max = -1000;
    long i_fa = -1;
    size_t first = SPH_OPT(run, boundary) == BOUNDARY_REPULSIVE ? (size_t)k->nstart - 1
                                                                 : (size_t)k->nb;
    /* in parallel, each thread over the particles of its share (shares.h)
     * (those in its cache), then the threads' maxima merged: the largest
     * |a|, ties to the last particle, as a serial pass finds it */
#pragma omp parallel
    {
        sph_real my_fa = -1000, my_cs = -1000;
        long my_i = -1;
        size_t a, b;
        sph_share(&run->shares, first, p->n, &a, &b);
        for (size_t i = a; i < b; i++) {
            sph_real fa = r_sqrt(p->ax[i] * p->ax[i] + p->az[i] * p->az[i]);
            if (fa >= my_fa) { /* ties go to the last particle */
                my_i = (long)i;
                my_fa = fa;
            }
            if (p->cs[i] >= my_cs)
                my_cs = p->cs[i];
        }
#pragma omp critical
        {
            if (my_i >= 0 && (i_fa < 0 || my_fa > fa_max || (my_fa == fa_max && my_i > i_fa))) {
                i_fa = my_i;
                fa_max = my_fa;
            }
            if (my_cs >= cs_max)
                cs_max = my_cs;
        }
    }
    sph_real fa_sqrt;
    if (i_fa >= 0) {
        sph_real ax = p->ax[i_fa] + k->grx, az = p->az[i_fa] + k->grz;
        fa_sqrt = r_pow(ax * ax + az * az, R(0.25));
    } else {
        fa_sqrt = r_pow(k->grx * k->grx + k->grz * k->grz, R(0.25));
    }
    sph_real dt1 = r_sqrt(k->h) / fa_sqrt;
    sph_real dt2 = cs_max > R(0.0) ? k->h / (cs_max + k->h * run->visc_dt) : dt1;
    run->dtinfo.dt1 = dt1;
    run->dtinfo.dt2 = dt2;
    run->dtinfo.dt_new = k->cfl * r_min(dt1, dt2);
    return run->dtinfo.dt_new;
}
