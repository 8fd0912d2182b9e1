#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"
#include "sph_array.h"

void io_bodies_write(struct strbuf *sb, const struct sph_bodies_file *b)
{
    ftn_li_line(sb, b->flag);
    ftn_li_line(sb, b->nbfm);
    for (size_t i = 0; i < b->n; i++) {
        const struct sph_body_block *k = &b->bodies[i];
        ftn_li_line(sb, k->number);
        ftn_lr4_line(sb, k->mass);
        ftn_lr4_line(sb, k->inertia);
        ftn_lr4(sb, k->xdim);
        ftn_lr4_line(sb, k->zdim);
        ftn_lr4_line(sb, k->density);
        ftn_lr4_line(sb, k->specific_weight);
        ftn_lr4_line(sb, k->friction);
        if (k->centre_double) {
            ftn_lr8(sb, k->xc_d);
            ftn_lr8_line(sb, k->zc_d);
        } else {
            ftn_lr4(sb, k->xc);
            ftn_lr4_line(sb, k->zc);
        }
        ftn_lr4(sb, k->u);
        ftn_lr4(sb, k->w);
        ftn_lr4_line(sb, k->omega);
        ftn_li_line(sb, k->last);
    }
}

void io_bodies_free(struct sph_bodies_file *b)
{
    free(b->bodies);
    memset(b, 0, sizeof *b);
}

/* one record of two or three reals */
static enum sph_status reals(struct ld_reader *r, const char *f1, float *v1, const char *f2,
                             float *v2, const char *f3, float *v3, struct sph_err *err)
{
    enum sph_status st;
    ld_begin(r);
    if ((st = ld_f32(r, f1, v1, err)) || (st = ld_f32(r, f2, v2, err)) ||
        (f3 && (st = ld_f32(r, f3, v3, err))))
        return st;
    ld_end(r);
    return SPH_OK;
}

/* the centre's record, in double and in float */
static enum sph_status centre(struct ld_reader *r, struct sph_body_block *k, struct sph_err *err)
{
    enum sph_status st;
    ld_begin(r);
    if ((st = ld_f64(r, "Box_XC", &k->xc_d, err)) || (st = ld_f64(r, "Box_ZC", &k->zc_d, err)))
        return st;
    ld_end(r);
    k->xc = (float)k->xc_d;
    k->zc = (float)k->zc_d;
    return SPH_OK;
}

enum sph_status io_bodies_read(const char *text, size_t len, const char *name,
                               struct sph_bodies_file *b, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    size_t cap = 0;
    memset(b, 0, sizeof *b);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "floating-body flag", &b->flag, err)) ||
        (st = ld_line_int(&r, "nbfm", &b->nbfm, err)))
        return st;
    while (!ld_at_eof(&r)) {
        struct sph_body_block *k = SPH_PUSH(b->bodies, b->n, cap);
        if (!k) {
            st = sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            break;
        }
        if ((st = ld_line_int(&r, "num_FB", &k->number, err)) ||
            (st = ld_line_f32(&r, "bigMass", &k->mass, err)) ||
            (st = ld_line_f32(&r, "bigInertiaYY", &k->inertia, err)) ||
            (st = reals(&r, "XcylinderDimension", &k->xdim, "ZcylinderDimension", &k->zdim, NULL,
                        NULL, err)) ||
            (st = ld_line_f32(&r, "cylinderDensity", &k->density, err)) ||
            (st = ld_line_f32(&r, "FB_SpecificWeight", &k->specific_weight, err)) ||
            (st = ld_line_f32(&r, "friction_coeff", &k->friction, err)) ||
            (st = centre(&r, k, err)) ||
            (st = reals(&r, "bigU", &k->u, "bigW", &k->w, "bigOmega", &k->omega, err)) ||
            (st = ld_line_int(&r, "nb_FB", &k->last, err)))
            break;
    }
    if (st)
        io_bodies_free(b);
    return st;
}
