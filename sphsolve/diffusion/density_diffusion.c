#include "density_diffusion.h"

#include <math.h>

#include "../load.h"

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

enum sph_status diffusion_setup(struct sph_run *run, const char *path, struct sph_err *err)
{
    struct sph_params *k = &run->par;
    const int dd = SPH_OPT(run, density_diffusion);
    k->dd_coef = k->dd_a = R(0.0);
    k->dd_dsph = dd == DENSITY_DIFFUSION_ANTUONO;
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
