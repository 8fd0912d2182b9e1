#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"

void io_obstacle_write(struct strbuf *sb, const struct sph_obstacle_file *o)
{
    ftn_li(sb, o->flag);
    sb_putc(sb, '\n');
    for (size_t i = 0; i < o->n; i++) {
        const struct sph_obstacle_block *b = &o->obstacles[i];
        ftn_li(sb, 1);
        sb_putc(sb, '\n');
        ftn_lr8(sb, b->xmin);
        sb_putc(sb, '\n');
        ftn_lr8(sb, b->xmax);
        sb_putc(sb, '\n');
        /* two zeros: the y extent of the 3-D code */
        ftn_lr4(sb, 0.0f);
        sb_putc(sb, '\n');
        ftn_lr4(sb, 0.0f);
        sb_putc(sb, '\n');
        ftn_lr4(sb, b->zinf);
        sb_putc(sb, '\n');
        ftn_lr8(sb, b->zmax);
        sb_putc(sb, '\n');
        ftn_lr4(sb, b->slope);
        sb_putc(sb, '\n');
    }
}

void io_obstacle_free(struct sph_obstacle_file *o)
{
    free(o->obstacles);
    memset(o, 0, sizeof *o);
}

enum sph_status io_obstacle_read(const char *text, size_t len, const char *name,
                                 struct sph_obstacle_file *o, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(o, 0, sizeof *o);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "obstacle flag", &o->flag, err)))
        return st;
    size_t cap = 0;
    while (!ld_at_eof(&r)) {
        int marker = 0;
        float y0 = 0, y1 = 0;
        if ((st = ld_line_int(&r, "obstacle marker", &marker, err)))
            goto fail;
        if (marker != 1) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: obstacle marker: expected 1, got %d", name,
                          r.line - 1, marker);
            goto fail;
        }
        if (o->n == cap) {
            cap = cap ? 2 * cap : 4;
            struct sph_obstacle_block *p = realloc(o->obstacles, cap * sizeof *p);
            if (!p) {
                io_obstacle_free(o);
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            o->obstacles = p;
        }
        struct sph_obstacle_block *b = &o->obstacles[o->n];
        memset(b, 0, sizeof *b);
        if ((st = ld_line_f64(&r, "XXmin", &b->xmin, err)) ||
            (st = ld_line_f64(&r, "XXmax", &b->xmax, err)) ||
            (st = ld_line_f32(&r, "YYmin", &y0, err)) || (st = ld_line_f32(&r, "YYmax", &y1, err)) ||
            (st = ld_line_f32(&r, "ZZinf", &b->zinf, err)) ||
            (st = ld_line_f64(&r, "ZZmax", &b->zmax, err)) ||
            (st = ld_line_f32(&r, "slope", &b->slope, err)))
            goto fail;
        o->n++;
    }
    return SPH_OK;
fail:
    io_obstacle_free(o);
    return st;
}
