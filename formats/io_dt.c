#include "io_dt.h"

#include <stdlib.h>
#include <string.h>

#define F(key, desc, member) { key, desc, "s", IO_F32, IO_LR4, offsetof(struct sph_dt_row, member) }

const struct io_field io_dt_fields[IO_DT_NFIELDS] = {
    F("time", "simulated time after the step", time),
    F("dt1", "force-based time-step bound", dt1),
    F("dt2", "Courant/viscous time-step bound", dt2),
    F("dt_new", "time step for the next step", dt_new),
};

void io_dt_header(struct strbuf *sb) { sb_puts(sb, " time dt1 dt2 dt_new\n"); }

void io_dt_row(struct strbuf *sb, const struct sph_dt_row *row)
{
    for (int i = 0; i < IO_DT_NFIELDS; i++)
        io_put_value(sb, &io_dt_fields[i], row);
    sb_putc(sb, '\n');
}

enum sph_status io_dt_read(const char *text, size_t len, const char *name,
                           struct sph_dt_row **rows, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    ld_init(&r, name, text, len);
    *rows = NULL;
    *n = 0;
    /* the header is one record of text */
    ld_begin(&r);
    ld_end(&r);
    size_t cap = 0;
    while (!ld_at_eof(&r)) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 64;
            struct sph_dt_row *p = realloc(*rows, cap * sizeof **rows);
            if (!p) {
                free(*rows);
                *rows = NULL;
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            *rows = p;
        }
        struct sph_dt_row *row = &(*rows)[*n];
        memset(row, 0, sizeof *row);
        ld_begin(&r);
        for (int i = 0; i < IO_DT_NFIELDS; i++) {
            enum sph_status st = io_get_value(&r, &io_dt_fields[i], row, err);
            if (st) {
                free(*rows);
                *rows = NULL;
                *n = 0;
                return st;
            }
        }
        ld_end(&r);
        (*n)++;
    }
    return SPH_OK;
}
