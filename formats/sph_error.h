/* Status codes and error messages shared by every sphysics-c library.
 *
 * Library functions return an enum sph_status and fill a struct sph_err with
 * a message of the form "file:line: field: expected X, got 'Y'". Only main()
 * prints it; the status doubles as the process exit code. */
#ifndef SPH_ERROR_H
#define SPH_ERROR_H

#include <stddef.h>

enum sph_status {
    SPH_OK = 0,
    SPH_EFAIL = 1,  /* run failure: I/O error, out of memory, blow-up */
    SPH_EINPUT = 2, /* bad input or usage */
};

struct sph_err {
    char msg[1024];
};

#if defined(__GNUC__)
#define SPH_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define SPH_PRINTF(a, b)
#endif

/* Formats the message into err (if not NULL) and returns status. */
enum sph_status sph_fail(struct sph_err *err, enum sph_status status, const char *fmt, ...)
    SPH_PRINTF(3, 4);

/* Prefixes an existing message: "prefix: old message". */
void sph_err_prefix(struct sph_err *err, const char *fmt, ...) SPH_PRINTF(2, 3);

/* Returns from the enclosing function when expr fails (readers chain many
 * checks). */
#define SPH_TRY(expr)                                                                             \
    do {                                                                                          \
        enum sph_status sph_try_ = (expr);                                                        \
        if (sph_try_)                                                                             \
            return sph_try_;                                                                      \
    } while (0)

#endif
