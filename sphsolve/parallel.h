/* Threads: OpenMP where the compiler has it. Particle loops work element
 * by element (most take their part by the threads' shares: shares.h), so
 * their results do not depend on the number of threads; the pair sweeps
 * get the same property from their row order (sweep.h), the time step's
 * maximum from its ties going to the last particle. Sums over particles
 * (energies) stay serial: their order is part of the result. */
#ifndef SPH_PARALLEL_H
#define SPH_PARALLEL_H

#include <stddef.h>

#if defined(_OPENMP)
#include <omp.h>
#define SPH_PARALLEL_FOR _Pragma("omp parallel for schedule(static)")
static inline int sph_threads(void) { return omp_get_max_threads(); }
static inline void sph_set_threads(int n) { omp_set_num_threads(n); }
/* inside a parallel region: the team's size and this thread's number */
static inline int sph_thread_count(void) { return omp_get_num_threads(); }
static inline int sph_thread_num(void) { return omp_get_thread_num(); }
#else
#define SPH_PARALLEL_FOR
static inline int sph_threads(void) { return 1; }
static inline void sph_set_threads(int n) { (void)n; }
static inline int sph_thread_count(void) { return 1; }
static inline int sph_thread_num(void) { return 0; }
#endif

/* Inside a parallel region: this thread's part [*a, *b) of [lo, hi) in the
 * split of schedule(static) (the first hi - lo mod T threads one more):
 * the threads' shares (shares.h) where no cuts are set for the team. */
static inline void sph_static_share(size_t lo, size_t hi, size_t *a, size_t *b)
{
    const size_t nt = (size_t)sph_thread_count(), t = (size_t)sph_thread_num();
    const size_t m = hi - lo, q = m / nt, r = m % nt;
    *a = lo + t * q + (t < r ? t : r);
    *b = *a + q + (t < r);
}

#endif
