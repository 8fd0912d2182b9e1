#include "density_diffusion.h"

#include <math.h>

#include "../load.h"
#include "../parallel.h"

_Static_assert(sizeof(((struct sph_params *)0)->dd_series) ==
                   DD_SERIES_TERMS * sizeof(((struct sph_params *)0)->dd_series[0]),
               "the series' storage holds DD_SERIES_TERMS terms");

/* The binomial series of (1 + x)^alpha - 1: c[k] is the coefficient of
 * x^(k+1). Returns the largest remainder over |x| <= xmax (terms 17 to 200,
 * absolute), relative to the first term alpha xmax. */
static double series(double alpha, double xmax, double c[DD_SERIES_TERMS])
{
    double ck = 1.0;
    double rest = 0, xk = 1;
    for (int k = 1; k <= 200; k++) {
        ck *= (alpha - (k - 1)) / k;
        xk *= xmax;
        if (k <= DD_SERIES_TERMS)
            c[k - 1] = ck;
        else
            rest += fabs(ck) * xk;
    }
    return rest / (fabs(alpha) * xmax);
}

static inline long cell_coord(sph_pos v, sph_real vmin, sph_real one_over_2h)
{
    return (long)floor((double)((sph_real)(v - vmin) * one_over_2h));
}

void diffusion_inner(struct sph_run *run)
{
    const struct sph_params *k = &run->par;
    const struct sph_cells *c = &run->cells;
    struct sph_particles *p = &run->p;
    const int *start = c->start[KIND_BOUNDARY], *list = c->list[KIND_BOUNDARY];
    const size_t nb = (size_t)k->nb;
    for (size_t i = 0; i < nb; i++)
        p->dd_inner[i] = R(0.0);
    SPH_PARALLEL_FOR
    for (size_t i = nb; i < p->n; i++) {
        /* the boundary lists of the cells around i's: the force sweep's
         * candidates, tested at the current positions */
        const long ix = cell_coord(p->x[i], c->xmin, k->one_over_2h);
        const long iz = cell_coord(p->z[i], c->zmin, k->one_over_2h);
#if SPH_DIM == 3
        const long iy = cell_coord(p->y[i], c->ymin, k->one_over_2h), ny = c->ncy;
#else
        const long iy = 0, ny = 1;
#endif
        int near = 0;
        for (long cz = iz - 1; cz <= iz + 1 && !near; cz++)
            for (long cy = iy - (SPH_DIM == 3); cy <= iy + (SPH_DIM == 3) && !near; cy++)
                for (long cx = ix - 1; cx <= ix + 1 && !near; cx++) {
                    if (cx < 0 || cx >= c->ncx || cy < 0 || cy >= ny || cz < 0 || cz >= c->ncz)
                        continue;
                    const long cell = cx + cy * c->ncx + cz * c->ncxy;
                    if (cell >= c->nct)
                        continue;
                    for (int e = start[cell]; e < start[cell + 1] && !near; e++) {
                        const int j = list[e];
                        const sph_pos dx = p->x[i] - p->x[j], dz = p->z[i] - p->z[j];
                        SPH_3D(const sph_pos dy = p->y[i] - p->y[j];)
                        const sph_real rr2 = (sph_real)(dx * dx SPH_3D(+dy * dy) + dz * dz);
                        near = rr2 < k->fourh2;
                    }
                }
        p->dd_inner[i] = near ? R(0.0) : R(1.0);
    }
}

enum sph_status diffusion_setup(struct sph_run *run, const char *path, struct sph_err *err)
{
    struct sph_params *k = &run->par;
    const int dd = SPH_OPT(run, density_diffusion);
    k->dd_coef = k->dd_a = R(0.0);
    k->dd_dsph = dd == DENSITY_DIFFUSION_ANTUONO;
    k->dd_walls = diffusion_beside_walls(run);
    for (int q = 0; q < DD_SERIES_TERMS; q++)
        k->dd_series[q] = R(0.0);
    if (dd == DENSITY_DIFFUSION_NONE)
        return SPH_OK;
    if (!(k->cs0 > 0))
        return sph_fail(err, SPH_EINPUT,
                        "%s: density_diffusion: needs a reference sound speed c0 (the Tait or "
                        "Morris equation of state), the case has the %s one",
                        path, SPH_OPT(run, eos) == EOS_IDEAL_GAS ? "ideal-gas" : "legacy Morris");
    k->dd_coef = R(8.0) * k->dd_delta * k->h * k->cs0;
    if (dd != DENSITY_DIFFUSION_FOURTAKAS)
        return SPH_OK;
    if (SPH_OPT(run, eos) != EOS_TAIT)
        return sph_fail(err, SPH_EINPUT,
                        "%s: density_diffusion: fourtakas: its hydrostatic correction is the Tait "
                        "equation of state's; the case has %s (use molteni)",
                        path, SPH_OPT(run, eos) == EOS_MORRIS ? "Morris's" : "another");
    /* x = a z_ij, |z_ij| < 2h within the kernel's support */
    const double a = (double)k->rho0 * (double)k->g / (double)k->B;
    const double xmax = a * 2.0 * (double)k->h;
    double c[DD_SERIES_TERMS];
    const double rest = xmax < 0.5 ? series(1.0 / (double)k->gamma, xmax, c) : 1.0;
    if (!(rest < 1e-16))
        return sph_fail(err, SPH_EINPUT,
                        "%s: density_diffusion: fourtakas: rho0 g 2h / B = %.3g: the sound speed "
                        "is too low for the hydrostatic correction's series (it is exact for "
                        "values up to about 0.1; raise coefficient or use molteni)",
                        path, xmax);
    k->dd_a = (sph_real)a;
    for (int q = 0; q < DD_SERIES_TERMS; q++)
        k->dd_series[q] = (sph_real)c[q];
    return SPH_OK;
}
