/* Wendland quintic (C2) kernel: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), with
 * the legacy's truncated constants 0.557 and 2.7852 (SOLVER_SPEC.md §4.3,
 * §12 item 13: it integrates to 0.99992). */
#ifndef SPH_KERNEL_WENDLAND_H
#define SPH_KERNEL_WENDLAND_H

#include "../run.h"
#include "kernel_q.h"

static inline void kernel_wendland_init(struct sph_params *k, sph_real pi)
{
    (void)pi;
    k->awen = R(0.557) / k->h2;
    k->bwen = -R(2.7852) / (k->h2 * k->h);
    k->adh = k->awen;
    k->tensile = 0;
}

SPH_PAIR_FN void kernel_wendland(const struct sph_params *k, sph_real rr2, sph_pos drx,
                                   sph_pos drz, sph_real *wab, sph_real *frx, sph_real *frz)
{
    sph_real rad = r_sqrt(rr2);
    sph_real qq = kernel_q(k, rad);
    sph_real wqq = R(2.0) * qq + R(1.0);
    sph_real wqq1 = R(1.0) - R(0.5) * qq;
    sph_real wqq2 = wqq1 * wqq1;
    sph_real wqq3 = wqq2 * wqq1;
    sph_real wqq4 = wqq3 * wqq1;
    *wab = k->awen * wqq * wqq4;
    sph_real fac = k->bwen * qq * wqq3 / rad;
    *frx = (sph_real)(fac * drx);
    *frz = (sph_real)(fac * drz);
}

#endif
