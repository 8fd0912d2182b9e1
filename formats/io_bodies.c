#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"

void io_bodies_write(struct strbuf *sb, const struct sph_bodies_file *b)
{
    ftn_li(sb, b->flag);
    sb_putc(sb, '\n');
    ftn_li(sb, b->nbfm);
    sb_putc(sb, '\n');
    for (size_t i = 0; i < b->n; i++) {
        const struct sph_body_block *k = &b->bodies[i];
        ftn_li(sb, k->number);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->mass);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->inertia);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->xdim);
        ftn_lr4(sb, k->zdim);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->density);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->specific_weight);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->friction);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->xc);
        ftn_lr4(sb, k->zc);
        sb_putc(sb, '\n');
        ftn_lr4(sb, k->u);
        ftn_lr4(sb, k->w);
        ftn_lr4(sb, k->omega);
        sb_putc(sb, '\n');
        ftn_li(sb, k->last);
        sb_putc(sb, '\n');
    }
}

void io_bodies_free(struct sph_bodies_file *b)
{
    free(b->bodies);
    memset(b, 0, sizeof *b);
}

enum sph_status io_bodies_read(const char *text, size_t len, const char *name,
                               struct sph_bodies_file *b, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(b, 0, sizeof *b);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "floating-body flag", &b->flag, err)) ||
        (st = ld_line_int(&r, "nbfm", &b->nbfm, err)))
        return st;
    size_t cap = 0;
    while (!ld_at_eof(&r)) {
        if (b->n == cap) {
            cap = cap ? 2 * cap : 4;
            struct sph_body_block *p = realloc(b->bodies, cap * sizeof *p);
            if (!p) {
                io_bodies_free(b);
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            b->bodies = p;
        }
        struct sph_body_block *k = &b->bodies[b->n];
        memset(k, 0, sizeof *k);
        if ((st = ld_line_int(&r, "num_FB", &k->number, err)) ||
            (st = ld_line_f32(&r, "bigMass", &k->mass, err)) ||
            (st = ld_line_f32(&r, "bigInertiaYY", &k->inertia, err)))
            goto fail;
        ld_begin(&r);
        if ((st = ld_f32(&r, "XcylinderDimension", &k->xdim, err)) ||
            (st = ld_f32(&r, "ZcylinderDimension", &k->zdim, err)))
            goto fail;
        ld_end(&r);
        if ((st = ld_line_f32(&r, "cylinderDensity", &k->density, err)) ||
            (st = ld_line_f32(&r, "FB_SpecificWeight", &k->specific_weight, err)) ||
            (st = ld_line_f32(&r, "friction_coeff", &k->friction, err)))
            goto fail;
        ld_begin(&r);
        if ((st = ld_f32(&r, "Box_XC", &k->xc, err)) || (st = ld_f32(&r, "Box_ZC", &k->zc, err)))
            goto fail;
        ld_end(&r);
        ld_begin(&r);
        if ((st = ld_f32(&r, "bigU", &k->u, err)) || (st = ld_f32(&r, "bigW", &k->w, err)) ||
            (st = ld_f32(&r, "bigOmega", &k->omega, err)))
            goto fail;
        ld_end(&r);
        if ((st = ld_line_int(&r, "nb_FB", &k->last, err)))
            goto fail;
        b->n++;
    }
    return SPH_OK;
fail:
    io_bodies_free(b);
    return st;
}
