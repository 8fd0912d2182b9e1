/* Minimal assertions for the test programs: each failed check prints where
 * and what, and the program's exit status is the number of failures. */
#ifndef SPH_TEST_CHECK_H
#define SPH_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int check_failures;

#define CHECK(cond)                                                                               \
    do {                                                                                          \
        if (!(cond)) {                                                                            \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);              \
            check_failures++;                                                                     \
        }                                                                                         \
    } while (0)

#define CHECK_STR(got, want)                                                                      \
    do {                                                                                          \
        const char *g_ = (got), *w_ = (want);                                                     \
        if (strcmp(g_, w_) != 0) {                                                                \
            fprintf(stderr, "%s:%d: got  [%s]\n%*s want [%s]\n", __FILE__, __LINE__, g_,          \
                    (int)strlen(__FILE__) + 8, "", w_);                                           \
            check_failures++;                                                                     \
        }                                                                                         \
    } while (0)

#define CHECK_INT(got, want)                                                                      \
    do {                                                                                          \
        long g_ = (long)(got), w_ = (long)(want);                                                 \
        if (g_ != w_) {                                                                           \
            fprintf(stderr, "%s:%d: %s = %ld, want %ld\n", __FILE__, __LINE__, #got, g_, w_);     \
            check_failures++;                                                                     \
        }                                                                                         \
    } while (0)

#define CHECK_NEAR(got, want, tol)                                                                \
    do {                                                                                          \
        double g_ = (double)(got), w_ = (double)(want);                                           \
        if (!(fabs(g_ - w_) <= (tol))) {                                                          \
            fprintf(stderr, "%s:%d: %s = %.10g, want %.10g (tolerance %g)\n", __FILE__, __LINE__, \
                    #got, g_, w_, (double)(tol));                                                 \
            check_failures++;                                                                     \
        }                                                                                         \
    } while (0)

/* The legacy reference folder, or NULL (then the caller skips). */
static inline const char *legacy_dir(void)
{
    const char *d = getenv("SPH_LEGACY_DIR");
    return d && *d ? d : NULL;
}

#define SKIP_CODE 77

static inline int check_summary(const char *name)
{
    if (check_failures)
        fprintf(stderr, "%s: %d check(s) failed\n", name, check_failures);
    else
        printf("%s: all checks passed\n", name);
    return check_failures ? 1 : 0;
}

#endif
