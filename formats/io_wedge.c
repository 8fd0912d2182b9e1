#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"

void io_wedge_write(struct strbuf *sb, const struct sph_wedge_file *w)
{
    ftn_li_line(sb, w->flag);
    if (w->flag == 1)
        ftn_lr4_line(sb, w->bed_slope);
}

enum sph_status io_wedge_read(const char *text, size_t len, const char *name,
                              struct sph_wedge_file *w, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(w, 0, sizeof *w);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "iopt_RaichlenWedge", &w->flag, err)))
        return st;
    if (w->flag == 1 && (st = ld_line_f32(&r, "bslope", &w->bed_slope, err)))
        return st;
    return SPH_OK;
}
