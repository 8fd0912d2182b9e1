/* The parallel decomposition of the default build's pair sweeps
 * (sweep.h): each thread takes a band of consecutive cell rows holding
 * about the same number of particles. */
#ifndef SPH_SWEEP_BAND_H
#define SPH_SWEEP_BAND_H

#include "parallel.h"
#include "run.h"

/* The smallest row R with at least `want` particles (both kinds) in the
 * rows below R. */
static inline int sweep_band_edge(const struct sph_cells *c, long want)
{
    if (want <= 0)
        return 0;
    for (int lz = 0; lz < c->ncz; lz++) {
        const int e = (lz + 1) * c->ncx;
        if ((long)c->start[KIND_BOUNDARY][e] + c->start[KIND_FLUID][e] >= want)
            return lz + 1;
    }
    return c->ncz;
}

/* The calling thread's band of rows [lz0, lz1): thread t of T starts
 * where t/T of the particles lie below. */
static inline void sweep_band(const struct sph_cells *c, int *lz0, int *lz1)
{
    const long nt = sph_thread_count(), t = sph_thread_num();
    const long total = (long)c->start[KIND_BOUNDARY][c->nct] + c->start[KIND_FLUID][c->nct];
    *lz0 = t == 0 ? 0 : sweep_band_edge(c, total * t / nt);
    *lz1 = t == nt - 1 ? c->ncz : sweep_band_edge(c, total * (t + 1) / nt);
}

#endif
