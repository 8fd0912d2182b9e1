/* A paddle's prescribed motion (wavemaker type 3): one record "time, x,
 * u" per line, list-directed. The generator places the paddle at the
 * first record's x; the solver follows the whole record. */
#ifndef SPH_IO_PADDLE_MOTION_H
#define SPH_IO_PADDLE_MOTION_H

#include <stddef.h>

#include "sph_error.h"

struct sph_paddle_motion {
    size_t n;
    float *t, *x, *u;
};

/* Reads every record (at least one); values must be finite. The times
 * need not increase: the legacy's own Case7 file restarts its clock after
 * 20 s (a coarse table, then a fine one). */
enum sph_status io_paddle_motion_read(const char *text, size_t len, const char *name,
                                      struct sph_paddle_motion *m, struct sph_err *err);
void io_paddle_motion_free(struct sph_paddle_motion *m);

#endif
