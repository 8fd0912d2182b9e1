/* Fluid: rectangular fill regions, sets of particles and drops
 * (GENERATOR_SPEC.md §5.11). The fill keeps every quirk of the legacy
 * fill_part, because they decide which rows and columns exist: rows start at
 * the floor whatever ZMin says, the top is capped at h_SWL, and the x range
 * is filtered with relative factors (0.999 X0, 0.999 X1 + dx/2). */
#include <math.h>

#include "gen.h"

/* Inside the fluid-free margin of a trapezoid? Only active when the last
 * obstacle entered was a trapezoid (GENERATOR_SPEC.md §5.11.2). */
static int excluded_by_trapezoid(const struct gen *g, double x1, double z1)
{
    const struct sph_case *c = g->c;
    if (c->last_obstacle_shape != OBST_TRAPEZOID)
        return 0;
    const double dz = g->dz;
    for (size_t t = 0; t < c->obstacles.n; t++) {
        const struct case_obstacle *o = &c->obstacles.v[t];
        if (o->shape != OBST_TRAPEZOID)
            continue;
        const float *x = o->tx, *z = o->tz;
        float zt;
        if (x1 >= x[3]) {
            continue;
        } else if (x1 >= x[2]) {
            zt = (float)(z[2] + (x1 - x[2]) * ((z[3] - z[2]) / (x[3] - x[2])));
            if (z1 < zt + (0.75f + 0.5f) * dz)
                return 1;
        } else if (x1 >= x[1]) {
            zt = (float)(((int)(z[1] / dz) + 1) * dz);
            if (z1 < zt + 0.75f * dz)
                return 1;
        } else if (x1 >= x[0]) {
            zt = (float)(z[0] + (x1 - x[0]) * ((z[1] - z[0]) / (x[1] - x[0])));
            if (z1 < zt + 0.75f * dz)
                return 1;
        }
    }
    return 0;
}

static int emit_fluid(struct gen *g, double x, double z, float u, float w, double zzmax)
{
    int nn = gen_emit(g, x, z, u, w);
    if (!nn)
        return -1;
    gen_hydrostatic(g, nn, zzmax);
    return 0;
}

int gen_fill(struct gen *g, const struct case_fill *f)
{
    const struct sph_case *c = g->c;
    const double dx = g->dx, dz = g->dz;
    const double x0 = f->xmin;
    const float x1_in = (float)f->xmax, z1_in = (float)f->zmax;
    const int nend = (int)lround(f->xmax / dx), nini = (int)lround(f->xmin / dx);
    double xxmin = nini * dx, xxmax = nend * dx;
    /* keep the entered XMin unless the snapped one lies within
     * [0.495, 0.5] vnorm dx of it */
    if (xxmin > x0 + g->vnorm_mass * 0.5f * dx)
        xxmin = x0;
    else if (xxmin < x0 + 0.99f * g->vnorm_mass * 0.5f * dx)
        xxmin = x0;
    int lend = (int)lround(f->zmax / dz);
    double zzmax = lend * dz;
    int lini = (int)lround(f->zmin / dz);
    double zzmin = lini * dz;
    if (zzmax > c->h_swl)
        zzmax = c->h_swl;
    if (c->boundary == 1) {
        lini = lini - 1;
        zzmin = (lini + 0.5f) * dz;
    }
    const float tb = tanf(g->beta);
    const float zzmin_bc1 = 0.0f; /* the legacy's hk at the first column, or unset: 0 */
    for (int i = nini; i <= nend; i++) {
        float hk = (float)((i - nini) * dx * tb + 0.0f);
        float zzinf = fminf(zzmin_bc1, hk);
        int ka = (int)(zzinf / dz), kb = (int)(zzmax / dz);
        if (kb * dz < z1_in)
            kb++;
        for (int k = ka; k <= kb; k++) {
            double x1 = xxmin + (i - nini) * dx;
            double z1 = zzinf + (k - ka) * dz;
            if (excluded_by_trapezoid(g, x1, z1))
                continue;
            float hk2 = (float)((x1 - nini * dx) * tb + 0.0f);
            if (z1 > 1.001f * hk2 + 0.25f * dz && z1 < 1.001f * zzmax && x1 > 0.999f * x0 &&
                x1 < 0.999f * x1_in + 0.5f * dx)
                if (emit_fluid(g, x1, z1, 0, 0, zzmax))
                    return -1;
            if (c->lattice != 2)
                continue;
            double xb = xxmin + (i - nini + 0.5f) * dx;
            double zb = zzinf + (k - ka + 0.5f) * dz;
            if (!(xb <= 1.001f * xxmax && zb <= 1.001f * zzmax))
                continue;
            if (c->boundary == 1) {
                hk2 = (float)((xb - nini * dx) * tb + 0.0f);
                if (!(zb > 1.001f * hk2 + 0.25f * dz && zb < 1.001f * zzmax && xb > 0.999f * x0 &&
                      xb < 0.999f * x1_in + 0.5f * dx))
                    continue;
            }
            if (emit_fluid(g, xb, zb, 0, 0, zzmax))
                return -1;
        }
    }
    /* the boundary-pressure correction uses the box of the last region */
    g->fill_xmin = xxmin;
    g->fill_xmax = xxmax;
    g->fill_zmin = zzmin;
    g->fill_zmax = zzmax;
    return 0;
}

int gen_set(struct gen *g)
{
    const struct sph_case *c = g->c;
    for (size_t k = 0; k < c->set_particles.n; k++) {
        const struct case_set_particle *s = &c->set_particles.v[k];
        /* reference level = own height: rho0, zero pressure */
        if (emit_fluid(g, s->x, s->z, s->u, s->w, s->z))
            return -1;
    }
    return 0;
}

int gen_drop(struct gen *g)
{
    const struct case_drop *d = &g->c->drop;
    const double dx = g->dx, dz = g->dz;
    const int nend = (int)lround((d->xc + d->radius) / dx), nini = (int)lround((d->xc - d->radius) / dx);
    const int lend = (int)lround((d->zc + d->radius) / dz), lini = (int)lround((d->zc - d->radius) / dz);
    const double zzmax = lend * dz;
    for (int i = nini; i <= nend; i++) {
        for (int k = lini; k <= lend; k++) {
            float xd = (float)((i + 0.5f) * dx - d->xc);
            xd = xd * xd;
            float zd = (float)((k + 0.5f) * dz - d->zc);
            zd = zd * zd;
            if (fabsf(sqrtf(xd + 0.0f + zd)) <= d->radius) {
                if (emit_fluid(g, (i + 0.5f) * dx, (k + 0.5f) * dz, d->u, d->w, zzmax))
                    return -1;
                if (g->c->lattice == 2 &&
                    emit_fluid(g, (i + 1) * dx, (k + 1) * dz, d->u, d->w, zzmax))
                    return -1;
            }
        }
    }
    return 0;
}
