#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"

void io_gate_write(struct strbuf *sb, const struct sph_gate_file *g)
{
    ftn_li(sb, g->flag);
    sb_putc(sb, '\n');
    for (size_t i = 0; i < g->n; i++) {
        const struct sph_gate_block *b = &g->gates[i];
        ftn_li(sb, b->first);
        sb_putc(sb, '\n');
        ftn_li(sb, b->last);
        sb_putc(sb, '\n');
        ftn_lr4(sb, b->vx);
        ftn_lr4(sb, b->vz);
        sb_putc(sb, '\n');
        ftn_lr4(sb, b->t_start);
        sb_putc(sb, '\n');
    }
}

void io_gate_free(struct sph_gate_file *g)
{
    free(g->gates);
    memset(g, 0, sizeof *g);
}

enum sph_status io_gate_read(const char *text, size_t len, const char *name,
                             struct sph_gate_file *g, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(g, 0, sizeof *g);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "gate flag", &g->flag, err)))
        return st;
    size_t cap = 0;
    while (!ld_at_eof(&r)) {
        if (g->n == cap) {
            cap = cap ? 2 * cap : 4;
            struct sph_gate_block *p = realloc(g->gates, cap * sizeof *p);
            if (!p) {
                io_gate_free(g);
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            g->gates = p;
        }
        struct sph_gate_block *b = &g->gates[g->n];
        memset(b, 0, sizeof *b);
        if ((st = ld_line_int(&r, "first gate particle", &b->first, err)) ||
            (st = ld_line_int(&r, "last gate particle", &b->last, err)))
            goto fail;
        ld_begin(&r);
        if ((st = ld_f32(&r, "VXgate", &b->vx, err)) || (st = ld_f32(&r, "VZgate", &b->vz, err)))
            goto fail;
        ld_end(&r);
        if ((st = ld_line_f32(&r, "tgate", &b->t_start, err)))
            goto fail;
        g->n++;
    }
    return SPH_OK;
fail:
    io_gate_free(g);
    return st;
}
