/* A batch of interacting pairs (SOLVER_SPEC.md §4.2 order preserved).
 *
 * The sweep does not evaluate a pair where it finds it: it appends the
 * pairs closer than 2h to a batch (without a branch on the distance), and
 * when the batch is full, or the sweep reaches a point where other threads
 * must see its sums, it runs the batch in two passes:
 *  1. the costly, independent part of every pair over the whole batch: it
 *     reads the particle state, which the sweep does not change. First the
 *     particles' values are gathered pair by pair into consecutive arrays
 *     (1a), then the arithmetic runs vectorised over them: the kernel
 *     pass (W and grad W: pair/pair_kernel.h) and the pair body's terms
 *     (pressure, viscosity, rates: pair/pair_terms.h) (1b);
 *  2. the accumulation into both particles' sums, one pair after the other
 *     in the order the sweep found them.
 * Each sum therefore receives exactly the terms, in exactly the order, of a
 * pair-by-pair sweep: batching changes the speed, not the result. (The
 * default build first adds up the parts of each sum a pair contributes:
 * pair/pair_terms.h, PAIR_FOLDS.) */
#ifndef SPH_PAIR_BATCH_H
#define SPH_PAIR_BATCH_H

#include "sph_real.h"

/* per pair: the inputs pass 1a gathers, and the terms pass 1b writes
 * for each of the two particles (pair/pair_terms.h: PAIR_INPUTS,
 * PAIR_TERMS, checked there) */
#define SPH_BATCH_INPUTS (18 SPH_3D(+2))
#define SPH_BATCH_TERMS (15 SPH_3D(+3))

/* 128 pairs: about 50 KB with every row, of which a run touches the rows of
 * its terms (Case3: about 40 KB); 64 pairs measured 4 % slower, 256 within
 * 1 % (tests/bench/RESULTS.md) */
#define SPH_BATCH_CAP 128
/* rows of the per-term arrays are padded off a power of two, so that a
 * pair's terms do not all fall into the same few cache sets */
#define SPH_BATCH_LD (SPH_BATCH_CAP + 8)

struct pair_batch {
    int n;
    /* 1 while the batch holds pairs seen across the x-periodic seam: their
     * separations (drx, [dry,] drz) come from the search, not from the positions */
    int given_dr;
    /* 1 for a batch of pairs of a boundary and a fluid particle only, which
     * the body treats apart (pair/force_sweep.h: FORCE_WALL_TERMS) */
    int walls;
    /* slack: the search stores whole vectors (pair_search.h) */
    _Alignas(64) int i[SPH_BATCH_CAP + 8];
    _Alignas(64) int j[SPH_BATCH_CAP + 8];
    _Alignas(64) sph_pos drx[SPH_BATCH_CAP + 8];
    _Alignas(64) sph_pos drz[SPH_BATCH_CAP + 8];
    SPH_3D(_Alignas(64) sph_pos dry[SPH_BATCH_CAP + 8];)
    _Alignas(64) sph_real wab[SPH_BATCH_LD];                   /* the filters' kernel pass */
    _Alignas(64) sph_real frx[SPH_BATCH_LD], frz[SPH_BATCH_LD]; /* grad W, for the repulsive walls */
    SPH_3D(_Alignas(64) sph_real fry[SPH_BATCH_LD];)
    _Alignas(64) sph_real in[SPH_BATCH_INPUTS][SPH_BATCH_LD];
    _Alignas(64) sph_real ti[SPH_BATCH_TERMS][SPH_BATCH_LD];
    _Alignas(64) sph_real tj[SPH_BATCH_TERMS][SPH_BATCH_LD];
    /* scratch: the places of the pairs with a boundary particle
     * (boundary/pair_repulsive.h) */
    _Alignas(64) int wall[SPH_BATCH_CAP + 8];
};

#endif
