/* Tait equation of state: p = B ((rho/rho0)^gamma - 1) with the integer
 * gamma, c = c0 (rho/rho0)^3 (SOLVER_SPEC.md §5.1). */
#ifndef SPH_EOS_TAIT_H
#define SPH_EOS_TAIT_H

#include "../run.h"

/* x^n by binary powering, as the legacy's integer power (libgcc __powisf2)
 * computes it: the operation order decides the last bit. The exponent's
 * bits one after the other up to bit 5 (INDAT refuses |gamma| of 64 and
 * more: load.c), without a loop or a branch, so that a loop over the
 * particles vectorises; the squarings past the highest bit never reach y,
 * so the result is the loop's. */
static inline sph_real powi_legacy(sph_real x, int n)
{
    const unsigned m = n < 0 ? 0u - (unsigned)n : (unsigned)n;
    sph_real y = (m & 1u) ? x : R(1.0);
    for (unsigned bit = 1; bit < 6; bit++) {
        x = x * x;
        y = (m >> bit) & 1u ? y * x : y;
    }
    return n < 0 ? R(1.0) / y : y;
}

/* with the exponent n given (a constant where the caller wants the
 * powering unrolled) */
static inline void eos_tait_n(const struct sph_params *k, const int n, sph_real rho, sph_real *p,
                              sph_real *cs)
{
    sph_real r = rho / k->rho0;
    *p = k->B * (powi_legacy(r, n) - R(1.0));
    *cs = k->cs0 * (r * r * r);
}

static inline void eos_tait(const struct sph_params *k, sph_real rho, sph_real te, sph_real *p,
                            sph_real *cs)
{
    (void)te;
    eos_tait_n(k, k->i_gamma, rho, p, cs);
}

#endif
