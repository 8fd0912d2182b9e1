#include "io_dt.h"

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
    io_put_row(sb, io_dt_fields, IO_DT_NFIELDS, row);
}

enum sph_status io_dt_read(const char *text, size_t len, const char *name,
                           struct sph_dt_row **rows, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    ld_init(&r, name, text, len);
    *rows = NULL;
    /* the header is one record of text */
    ld_begin(&r);
    ld_end(&r);
    void *v = NULL;
    enum sph_status st = io_get_rows(&r, io_dt_fields, IO_DT_NFIELDS, sizeof **rows, &v, n, err);
    *rows = v;
    return st;
}
