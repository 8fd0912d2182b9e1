/* The threads' shares of the particles. Thread t takes the part
 * [lo + m cut[t], lo + m cut[t+1]) of a range of m particles, and every
 * particle loop takes its part by the same cuts, so that a particle is
 * handled by one thread in every pass and stays in that thread's cache
 * (moving data between cores costs more than most of these loops' work).
 *
 * The cuts start equal and follow the threads' measured speeds: a thread
 * on a slower core (one shared with other work, or a smaller core) gets
 * fewer particles, so that the others do not wait for it at the end of
 * every loop. Results do not depend on the cuts: every particle loop
 * works particle by particle, and the sweeps' order is the grid's. */
#ifndef SPH_SHARES_H
#define SPH_SHARES_H

#include <stddef.h>

#include "parallel.h"

#define SPH_SHARES_MAX 64

struct sph_shares {
    int nthr; /* the team size the cuts are for; 0 (or another team): equal parts */
    double cut[SPH_SHARES_MAX + 1];
    /* per thread, a cache line each: seconds spent on particles counted */
    struct {
        double busy, work;
        char pad[48];
    } acct[SPH_SHARES_MAX];
};

/* equal cuts for a team of nthr threads */
void sph_shares_init(struct sph_shares *s, int nthr);

/* inside a parallel region: this thread's part [*a, *b) of [lo, hi) */
static inline void sph_share(const struct sph_shares *s, size_t lo, size_t hi, size_t *a,
                             size_t *b)
{
    const int nt = sph_thread_count(), t = sph_thread_num();
    if (!s || nt != s->nthr) {
        sph_static_share(lo, hi, a, b);
        return;
    }
    const double m = (double)(hi - lo);
    *a = t == 0 ? lo : lo + (size_t)(m * s->cut[t]);
    *b = t + 1 == nt ? hi : lo + (size_t)(m * s->cut[t + 1]);
}

/* inside a parallel region: this thread spent `seconds` on `work` particles
 * of a loop whose particles cost alike */
static inline void sph_share_account(struct sph_shares *s, size_t work, double seconds)
{
    const int t = sph_thread_num();
    if (s && sph_thread_count() == s->nthr) {
        s->acct[t].busy += seconds;
        s->acct[t].work += (double)work;
    }
}

/* a clock for the accounts: seconds */
static inline double sph_share_clock(void)
{
#if defined(_OPENMP)
    return omp_get_wtime();
#else
    return 0;
#endif
}

/* outside a parallel region: new cuts from the threads' speeds since the
 * last call (halfway to the parts that would have taken them equally
 * long), then the accounts cleared */
void sph_shares_balance(struct sph_shares *s);

#endif
