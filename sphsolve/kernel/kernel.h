/* Kernels: one header per kernel, each with <name>_init (constants, in the
 * legacy order) and <name> (W and grad W for one pair), and this selector.
 * KERNEL_DISPATCH expands a statement once per kernel, so a caller can
 * instantiate its pair loop for each kernel and branch once, outside it. */
#ifndef SPH_KERNEL_H
#define SPH_KERNEL_H

#include "kernel_cubic.h"
#include "kernel_gaussian.h"
#include "kernel_quadratic.h"
#include "kernel_wendland.h"

/* Sets the kernel constants of run->par; returns 0, or -1 for an unknown
 * kernel. */
static inline int kernel_init(struct sph_params *k, int kernel, sph_real pi)
{
    switch (kernel) {
    case KERNEL_GAUSSIAN:
        kernel_gaussian_init(k, pi);
        return 0;
    case KERNEL_QUADRATIC:
        kernel_quadratic_init(k, pi);
        return 0;
    case KERNEL_CUBIC:
        kernel_cubic_init(k, pi);
        return 0;
    case KERNEL_WENDLAND:
        kernel_wendland_init(k, pi);
        return 0;
    }
    return -1;
}

/* W and grad W of the run's kernel, for tests and one-off uses (the sweeps
 * call the variant directly). */
static inline void kernel_eval(const struct sph_params *k, int kernel, sph_real rr2, sph_pos drx,
                               sph_pos drz, sph_real *wab, sph_real *frx, sph_real *frz)
{
    switch (kernel) {
    case KERNEL_GAUSSIAN:
        kernel_gaussian(k, rr2, drx, drz, wab, frx, frz);
        break;
    case KERNEL_QUADRATIC:
        kernel_quadratic(k, rr2, drx, drz, wab, frx, frz);
        break;
    case KERNEL_CUBIC:
        kernel_cubic(k, rr2, drx, drz, wab, frx, frz);
        break;
    default:
        kernel_wendland(k, rr2, drx, drz, wab, frx, frz);
        break;
    }
}

#endif
