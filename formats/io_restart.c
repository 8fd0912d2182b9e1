#include "io_restart.h"

#include <string.h>

#include "ftn_number.h"

void io_restart_write(struct strbuf *sb, const struct sph_restart *r)
{
    ftn_i(sb, r->itime, 8);
    ftn_e(sb, r->time, 16, 8);
    ftn_i(sb, r->ngrab, 8);
    ftn_e(sb, r->dt, 16, 8);
    sb_putc(sb, '\n');
}

enum sph_status io_restart_read(const char *text, size_t len, const char *name,
                                struct sph_restart *r, struct sph_err *err)
{
    /* The fields touch only through their blanks, so list-directed reading
     * of the four values accepts what (i8,e16.8,i8,e16.8) writes. */
    struct ld_reader rd;
    memset(r, 0, sizeof *r);
    ld_init(&rd, name, text, len);
    ld_begin(&rd);
    enum sph_status st;
    if ((st = ld_int(&rd, "itime", &r->itime, err)) || (st = ld_f64(&rd, "time", &r->time, err)) ||
        (st = ld_int(&rd, "ngrab", &r->ngrab, err)) || (st = ld_f64(&rd, "dt", &r->dt, err)))
        return st;
    ld_end(&rd);
    return SPH_OK;
}
