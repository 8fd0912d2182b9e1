#include "io_wedge_motion.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ld_reader.h"

void io_wedge_motion_free(struct sph_wedge_motion *m)
{
    free(m->t);
    free(m->x_cm);
    memset(m, 0, sizeof *m);
}

enum sph_status io_wedge_motion_read(const char *text, size_t len, const char *name,
                                     struct sph_wedge_motion *m, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    int n;
    memset(m, 0, sizeof *m);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "i_RBend (number of records)", &n, err)))
        return st;
    if (n < 1)
        return sph_fail(err, SPH_EINPUT, "%s:1: i_RBend: expected at least 1 record, got %d", name, n);
    /* no more records than the text has lines: a count of 2e9 must not
     * allocate before the reader finds the file short */
    size_t lines = 1;
    for (size_t k = 0; k < len; k++)
        lines += text[k] == '\n';
    if ((size_t)n > lines)
        return sph_fail(err, SPH_EINPUT, "%s:1: i_RBend: %d records announced, the file has %zu lines",
                        name, n, lines);
    m->t = malloc((size_t)n * sizeof *m->t);
    m->x_cm = malloc((size_t)n * sizeof *m->x_cm);
    if (!m->t || !m->x_cm) {
        io_wedge_motion_free(m);
        return sph_fail(err, SPH_EFAIL, "%s: out of memory for %d records", name, n);
    }
    for (int i = 0; i < n; i++) {
        if (ld_at_eof(&r)) {
            st = sph_fail(err, SPH_EINPUT, "%s: expected %d records 'time, x (cm)' after the count, got %d",
                          name, n, i);
            goto fail;
        }
        ld_begin(&r);
        if ((st = ld_f32(&r, "time", &m->t[i], err)) || (st = ld_f32(&r, "wedge x (cm)", &m->x_cm[i], err)))
            goto fail;
        const int line = r.read_line;
        ld_end(&r);
        if (!(isfinite(m->t[i]) && isfinite(m->x_cm[i]))) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: time, x: expected finite values", name, line);
            goto fail;
        }
        if (i > 0 && m->t[i] < m->t[i - 1]) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: time: expected no less than the previous record's %g, got %g",
                          name, line, (double)m->t[i - 1], (double)m->t[i]);
            goto fail;
        }
        m->n++;
    }
    return SPH_OK;
fail:
    io_wedge_motion_free(m);
    return st;
}
