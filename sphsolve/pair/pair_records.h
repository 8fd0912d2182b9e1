/* The default build's in-order pass on AVX-512: each particle's sums as
 * one record of consecutive lanes instead of one array per sum.
 *
 * The default build folds the terms of each accumulator (pair_terms.h:
 * PAIR_FOLDS), so every accumulator takes one term per pair. The pass
 * below turns a batch's term rows (one row per term, pairs along it) into
 * one record per pair and side (the terms along it, in the lanes of the
 * sums: the transposition of each block of eight pairs, in registers),
 * with the signs applied, and adds a pair's record to each particle's
 * record with one vector addition. Every lane is the same rounded
 * addition, of the same terms in the same order, as folded
 * pair_acc_add_i/_j (x - y is x + (-y) in IEEE arithmetic, zeros
 * included): the result does not change, only the number of loads and
 * stores.
 *
 * Lanes, in PAIR_TERM_LIST order of the terms the others fold into:
 * ax, az, ate, ar, ux, wx (the basic scheme: one 8-lane record per
 * particle), then dudx, dudz, dwdx, dwdz (with the velocity gradients:
 * 16 lanes, the last two in the second half). The records of all
 * particles (sph_cells.acc) are zeroed before a sweep and copied back
 * into the particle arrays after it (interaction.c). */
#ifndef SPH_PAIR_RECORDS_H
#define SPH_PAIR_RECORDS_H

#include "../pair_search.h"
#include "pair_terms.h"

#if SPH_SEARCH_AVX512 && !SPH_LEGACY_EXACT
#define SPH_PAIR_RECORDS 1
#else
#define SPH_PAIR_RECORDS 0
#endif

#if SPH_PAIR_RECORDS
/* the width of a particle's record (doubles) */
static inline int pair_record_width(unsigned groups) { return groups & PAIR_GROUP_GRAD ? 16 : 8; }

/* The lanes of a group set: for each, the term row it takes, i's and j's
 * sign, and the particle array of its sum; n: the number of lanes with a
 * term (the lanes past them hold zeros). */
struct pair_lanes {
    int n;
    int row[16];
    double si[16], sj[16];
    sph_real *field[16];
};

static inline void pair_lanes_of(struct sph_particles *p, unsigned groups, struct pair_lanes *l)
{
    int n = 0;
#define PAIR_LANE(name, acc, si_, sj_, group, into)                                              \
    if ((groups & PAIR_GROUP_##group) && TERM_##into == TERM_##name) {                            \
        l->row[n] = TERM_##name;                                                                  \
        l->si[n] = si_ 1.0;                                                                       \
        l->sj[n] = sj_ 1.0;                                                                       \
        l->field[n] = p ? p->acc : NULL;                                                          \
        n++;                                                                                      \
    }
    PAIR_TERM_LIST(PAIR_LANE)
#undef PAIR_LANE
    l->n = n;
    for (int k = n; k < 16; k++) {
        l->row[k] = 0; /* never read: pair_row8 gives zeros past n */
        l->si[k] = l->sj[k] = 0;
        l->field[k] = NULL;
    }
}

static inline __m512d pair_row8(const sph_real *row, int q0, int lane, const struct pair_lanes *l,
                                const double *sign)
{
    if (lane >= l->n)
        return _mm512_setzero_pd();
    /* the sign as a multiplication by +-1: exact */
    return _mm512_mul_pd(_mm512_loadu_pd(row + q0), _mm512_set1_pd(sign[lane]));
}

/* r[a][k] -> r[k][a]: the transposition of eight vectors of eight */
static inline __attribute__((always_inline)) void pair_transpose8(__m512d r[8])
{
    const __m512d t0 = _mm512_unpacklo_pd(r[0], r[1]), t1 = _mm512_unpackhi_pd(r[0], r[1]);
    const __m512d t2 = _mm512_unpacklo_pd(r[2], r[3]), t3 = _mm512_unpackhi_pd(r[2], r[3]);
    const __m512d t4 = _mm512_unpacklo_pd(r[4], r[5]), t5 = _mm512_unpackhi_pd(r[4], r[5]);
    const __m512d t6 = _mm512_unpacklo_pd(r[6], r[7]), t7 = _mm512_unpackhi_pd(r[6], r[7]);
    const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u1 = _mm512_shuffle_f64x2(t0, t2, 0xDD);
    const __m512d u2 = _mm512_shuffle_f64x2(t1, t3, 0x88), u3 = _mm512_shuffle_f64x2(t1, t3, 0xDD);
    const __m512d u4 = _mm512_shuffle_f64x2(t4, t6, 0x88), u5 = _mm512_shuffle_f64x2(t4, t6, 0xDD);
    const __m512d u6 = _mm512_shuffle_f64x2(t5, t7, 0x88), u7 = _mm512_shuffle_f64x2(t5, t7, 0xDD);
    r[0] = _mm512_shuffle_f64x2(u0, u4, 0x88);
    r[4] = _mm512_shuffle_f64x2(u0, u4, 0xDD);
    r[2] = _mm512_shuffle_f64x2(u1, u5, 0x88);
    r[6] = _mm512_shuffle_f64x2(u1, u5, 0xDD);
    r[1] = _mm512_shuffle_f64x2(u2, u6, 0x88);
    r[5] = _mm512_shuffle_f64x2(u2, u6, 0xDD);
    r[3] = _mm512_shuffle_f64x2(u3, u7, 0x88);
    r[7] = _mm512_shuffle_f64x2(u3, u7, 0xDD);
}

/* The sums of particles [i0, i1) from their records into the particle
 * arrays (l from pair_lanes_of with the particles): eight particles at a
 * time by the transposition above. The records are zeroed as they are
 * read, ready for the next sweep (they are zero from their allocation:
 * cells.c), so no pass of its own clears them. */
static inline void pair_records_unpack(double *acc, int width, size_t i0, size_t i1,
                                       const struct pair_lanes *l)
{
    size_t i = i0;
    for (; i + 8 <= i1; i += 8) {
        __m512d r[8];
        for (int k = 0; k < 8; k++)
            r[k] = _mm512_loadu_pd(acc + (i + (size_t)k) * (size_t)width);
        pair_transpose8(r);
        for (int a = 0; a < 8 && a < l->n; a++)
            _mm512_storeu_pd(l->field[a] + i, r[a]);
        for (int a = 8; a < l->n; a++)
            for (int k = 0; k < 8; k++)
                l->field[a][i + (size_t)k] = acc[(i + (size_t)k) * (size_t)width + (size_t)a];
        for (size_t e = 0; e < 8 * (size_t)width; e += 8)
            _mm512_storeu_pd(acc + i * (size_t)width + e, _mm512_setzero_pd());
    }
    for (; i < i1; i++)
        for (int a = 0; a < width; a++) {
            if (a < l->n)
                l->field[a][i] = acc[i * (size_t)width + (size_t)a];
            acc[i * (size_t)width + (size_t)a] = 0;
        }
}

/* The in-order pass: pair after pair in the order found, i's record in
 * registers over its consecutive pairs (as the scalar pass of
 * force_sweep.h). Each block of eight pairs is transposed from the term
 * rows (ti, tj[row x ld], folded: pair_terms.h) into its records in
 * registers, with the signs applied, and added from there. Lanes 8 and 9
 * (hi: the gradients) are interleaved pair by pair into two vectors per
 * side, four pairs each, and each pair's two lanes taken from there (in
 * registers: through memory, a wide store read back narrower at an offset
 * stalls the load). acc: the particles' records, width doubles each. The rows are read up to the
 * next multiple of eight pairs (they have that slack: SPH_BATCH_LD). */
static inline __attribute__((always_inline)) void
pair_records_apply(double *acc, const int *bi, const int *bj, int n, const sph_real *ti,
                   const sph_real *tj, int ld, const struct pair_lanes *l, const int hi)
{
    const size_t width = hi ? 16 : 8;
    int cur = bi[0];
    __m512d alo = _mm512_loadu_pd(acc + (size_t)cur * width);
    __m128d ahi = hi ? _mm_loadu_pd(acc + (size_t)cur * width + 8) : _mm_setzero_pd();
    for (int q0 = 0; q0 < n; q0 += 8) {
        __m512d ri[8], rj[8];
        for (int a = 0; a < 8; a++) {
            ri[a] = pair_row8(ti + (size_t)l->row[a] * ld, q0, a, l, l->si);
            rj[a] = pair_row8(tj + (size_t)l->row[a] * ld, q0, a, l, l->sj);
        }
        pair_transpose8(ri);
        pair_transpose8(rj);
        /* lanes 8 and 9, interleaved pair by pair: pairs 0-3 in h*[0], 4-7 in h*[1] */
        __m512d hi_i[2] = {_mm512_setzero_pd(), _mm512_setzero_pd()};
        __m512d hi_j[2] = {_mm512_setzero_pd(), _mm512_setzero_pd()};
        if (hi) {
            const __m512i first = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
            const __m512i second = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
            for (int side = 0; side < 2; side++) {
                const sph_real *t = side ? tj : ti;
                const double *sign = side ? l->sj : l->si;
                __m512d *h = side ? hi_j : hi_i;
                const __m512d a = pair_row8(t + (size_t)l->row[8] * ld, q0, 8, l, sign);
                const __m512d b = pair_row8(t + (size_t)l->row[9] * ld, q0, 9, l, sign);
                const __m512d lo = _mm512_unpacklo_pd(a, b), hh = _mm512_unpackhi_pd(a, b);
                h[0] = _mm512_permutex2var_pd(lo, first, hh);
                h[1] = _mm512_permutex2var_pd(lo, second, hh);
            }
        }
        const int m = n - q0 < 8 ? n - q0 : 8;
        /* the block's pairs, unrolled so that the records stay in registers */
#define PAIR_RECORD_ADD(k)                                                                        \
    if ((k) < m) {                                                                                \
        const int q = q0 + (k), i = bi[q], j = bj[q];                                             \
        if (i != cur) {                                                                           \
            _mm512_storeu_pd(acc + (size_t)cur * width, alo);                                     \
            if (hi)                                                                               \
                _mm_storeu_pd(acc + (size_t)cur * width + 8, ahi);                                \
            cur = i;                                                                              \
            alo = _mm512_loadu_pd(acc + (size_t)cur * width);                                     \
            if (hi)                                                                               \
                ahi = _mm_loadu_pd(acc + (size_t)cur * width + 8);                                \
        }                                                                                         \
        alo = _mm512_add_pd(alo, ri[k]);                                                          \
        double *aj = acc + (size_t)j * width;                                                     \
        _mm512_storeu_pd(aj, _mm512_add_pd(_mm512_loadu_pd(aj), rj[k]));                          \
        if (hi) {                                                                                 \
            ahi = _mm_add_pd(ahi, _mm512_extractf64x2_pd(hi_i[(k) / 4], (k) % 4));                \
            _mm_storeu_pd(aj + 8, _mm_add_pd(_mm_loadu_pd(aj + 8),                                \
                                             _mm512_extractf64x2_pd(hi_j[(k) / 4], (k) % 4)));    \
        }                                                                                         \
    }
        PAIR_RECORD_ADD(0)
        PAIR_RECORD_ADD(1)
        PAIR_RECORD_ADD(2)
        PAIR_RECORD_ADD(3)
        PAIR_RECORD_ADD(4)
        PAIR_RECORD_ADD(5)
        PAIR_RECORD_ADD(6)
        PAIR_RECORD_ADD(7)
#undef PAIR_RECORD_ADD
    }
    _mm512_storeu_pd(acc + (size_t)cur * width, alo);
    if (hi)
        _mm_storeu_pd(acc + (size_t)cur * width + 8, ahi);
}
#endif

#endif
