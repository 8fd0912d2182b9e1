/* x-periodicity (SOLVER_SPEC.md §9.7): the domain repeats in x with the
 * period xmax_container - xmin_container. Two operations, both formed in
 * double from the container limits and rounded to the working precision,
 * as the legacy forms them (its real(...)): a particle that leaves on one
 * side is put back on the other, and the separation of a pair seen across
 * the seam is taken to the neighbour's image. */
#ifndef SPH_PERIODIC_H
#define SPH_PERIODIC_H

#include "run.h"

/* x put back into the container, or x itself when it is inside */
static inline sph_pos periodic_wrap_x(const struct sph_run *run, sph_pos x)
{
    const double xmin = (double)run->xmin_container, xmax = (double)run->xmax_container;
    if (x > run->xmax_container)
        return (sph_pos)(sph_real)(((double)x - xmax) + xmin);
    if (x < run->xmin_container)
        return (sph_pos)(sph_real)(xmax - (xmin - (double)x));
    return x;
}

/* The separation x_i - x_j of a pair whose j lies in the cell one period
 * east of i's seam (east = 1: i in the last column, j in the first) or west
 * (east = 0: i in the first column, j in the last), taken to j's image. A
 * separation shorter than 4h is already the near one and stays. */
static inline sph_pos periodic_drx(const struct sph_run *run, sph_pos drx, sph_pos xi, sph_pos xj,
                                   int east)
{
    const double xmin = (double)run->xmin_container, xmax = (double)run->xmax_container;
    const sph_pos four_h = (sph_pos)(R(2.0) * run->par.two_h);
    if (east && drx > four_h)
        return -(sph_pos)(sph_real)((xmax - (double)xi) + ((double)xj - xmin));
    if (!east && drx < -four_h)
        return (sph_pos)(sph_real)(((double)xi - xmin) + (xmax - (double)xj));
    return drx;
}

#endif
