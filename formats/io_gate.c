#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"
#include "sph_array.h"

void io_gate_write(struct strbuf *sb, const struct sph_gate_file *g)
{
    ftn_li_line(sb, g->flag);
    for (size_t i = 0; i < g->n; i++) {
        const struct sph_gate_block *b = &g->gates[i];
        ftn_li_line(sb, b->first);
        ftn_li_line(sb, b->last);
        ftn_lr4(sb, b->vx);
        ftn_lr4_line(sb, b->vz);
        ftn_lr4_line(sb, b->t_start);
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
    size_t cap = 0;
    memset(g, 0, sizeof *g);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "gate flag", &g->flag, err)))
        return st;
    while (!ld_at_eof(&r)) {
        struct sph_gate_block *b = SPH_PUSH(g->gates, g->n, cap);
        if (!b) {
            io_gate_free(g);
            return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
        }
        if ((st = ld_line_int(&r, "first gate particle", &b->first, err)) ||
            (st = ld_line_int(&r, "last gate particle", &b->last, err)))
            break;
        ld_begin(&r);
        if ((st = ld_f32(&r, "VXgate", &b->vx, err)) || (st = ld_f32(&r, "VZgate", &b->vz, err)))
            break;
        ld_end(&r);
        if ((st = ld_line_f32(&r, "tgate", &b->t_start, err)))
            break;
    }
    if (st)
        io_gate_free(g);
    return st;
}
