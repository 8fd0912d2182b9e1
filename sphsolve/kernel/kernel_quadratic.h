/* Quadratic kernel: W = 3/(2 pi h^2) (q^2/4 - q + 1); SOLVER_SPEC.md §4.3. */
#ifndef SPH_KERNEL_QUADRATIC_H
#define SPH_KERNEL_QUADRATIC_H

#include "../run.h"
#include "kernel_q.h"

static inline void kernel_quadratic_init(struct sph_params *k, sph_real pi)
{
    sph_real a1 = R(10.0) / (pi * R(7.0));
    sph_real a2 = a1 / k->h2;
    k->aa = a1 / (k->h2 * k->h);
    k->b1 = R(21.0) * a2 / R(20.0);
    k->e1 = R(21.0) * k->aa / R(20.0);
    k->adh = k->b1;
    k->tensile = 0;
}

SPH_PAIR_FN void kernel_quadratic(const struct sph_params *k, sph_real rr2, sph_pos drx,
                                    sph_pos drz, sph_real *wab, sph_real *frx, sph_real *frz)
{
    sph_real rad = r_sqrt(rr2);
    sph_real qq = kernel_q(k, rad);
    *wab = k->b1 * (R(0.25) * qq * qq - qq + R(1.0));
    sph_real fac = k->e1 * (R(0.5) * qq - R(1.0)) / rad;
    *frx = (sph_real)(fac * drx);
    *frz = (sph_real)(fac * drz);
}

#endif
