#include "io_paddle_motion.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ld_reader.h"
#include "sph_array.h"

void io_paddle_motion_free(struct sph_paddle_motion *m)
{
    free(m->t);
    free(m->x);
    free(m->u);
    memset(m, 0, sizeof *m);
}

enum sph_status io_paddle_motion_read(const char *text, size_t len, const char *name,
                                      struct sph_paddle_motion *m, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st = SPH_OK;
    size_t cap = 0;
    memset(m, 0, sizeof *m);
    ld_init(&r, name, text, len);
    if (ld_at_eof(&r))
        return sph_fail(err, SPH_EINPUT, "%s:1: expected records 'time, x, u', got an empty file", name);
    while (!ld_at_eof(&r)) {
        if (m->n == cap) {
            cap = cap ? 2 * cap : 1024;
            if (SPH_RESIZE(m->t, cap) || SPH_RESIZE(m->x, cap) || SPH_RESIZE(m->u, cap)) {
                st = sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
                goto fail;
            }
        }
        size_t i = m->n;
        m->t[i] = m->x[i] = m->u[i] = 0;
        ld_begin(&r);
        if ((st = ld_f32(&r, "time", &m->t[i], err)) || (st = ld_f32(&r, "paddle x", &m->x[i], err)) ||
            (st = ld_f32(&r, "paddle u", &m->u[i], err)))
            goto fail;
        const int line = r.read_line;
        ld_end(&r);
        if (!(isfinite(m->t[i]) && isfinite(m->x[i]) && isfinite(m->u[i]))) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: time, x, u: expected finite values", name, line);
            goto fail;
        }
        m->n++;
    }
    return SPH_OK;
fail:
    io_paddle_motion_free(m);
    return st;
}
