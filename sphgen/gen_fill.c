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

/* Inside a floating body or within 0.99 spacings of it, in the body's own
 * frame (GENERATOR_SPEC.md §5.11.2, item 3). */
static int inside_body(const struct gen *g, const struct gen_body_shape *b, double x1, double z1)
{
    const double dx = g->dx, dz = g->dz;
    const float cx = b->type == BODY_SQUARE ? b->xc : b->xmin;
    const float cz = b->type == BODY_SQUARE ? b->zc : b->zmin;
    const float dxn = (float)(x1 - cx), dzn = (float)(z1 - cz);
    const float xt = dxn * cosf(b->angle) + dzn * sinf(b->angle);
    const float zt = -(dxn * sinf(b->angle)) + dzn * cosf(b->angle);
    if (b->type == BODY_SQUARE) {
        const float xtmin = (float)(-0.5f * b->xdim - 0.99f * dx);
        const float xtmax = (float)(0.5f * b->xdim + 0.99f * dx);
        const float ztmin = (float)(-0.5f * b->zdim - 0.99f * dz);
        const float ztmax = (float)(0.5f * b->zdim + 0.99f * dz);
        return xt > xtmin && xt < xtmax && zt > ztmin && zt < ztmax;
    }
    const float xtmin = (float)(-(0.99f * dx)), xtmax = (float)(b->bottom + 0.99f * dx);
    const float ratio = b->height_ratio / b->x_ratio, bot = b->bottom;
    float zo, xmin2, xmax2;
    if (xt < 0.5f * bot) {
        zo = fminf(ratio * xt, b->height);
        xmin2 = xt - (zt - zo) / ratio;
        xmax2 = xtmax;
    } else {
        zo = fminf(-(ratio * (xt - bot)), b->height);
        xmin2 = xtmin;
        xmax2 = xt + (zt - zo) / ratio;
        if (zo < 0.0f)
            zo = 0.0f;
    }
    const float ztmin = (float)(-(0.99f * dz)), ztmax = (float)(zo + 0.99f * dz);
    if (!(xt > xtmin && xt < xtmax))
        return 0;
    if (zt > ztmin && zt < ztmax)
        return 1;
    return zt < b->height + 0.5f * dz && xt > xmin2 && xt < xmax2;
}

/* Is the lattice point (x1, z1) kept clear of fluid? Behind the last
 * paddle of a beach, inside the sliding wedge, under a trapezoid, inside a
 * floating body. Rectangular obstacles clear nothing: the fill regions
 * must leave them out. */
static int excluded(const struct gen *g, double x1, double z1)
{
    const double dx = g->dx, dz = g->dz;
    if (g->paddle_exclusion) {
        const struct gen_paddle_shape *p = &g->last_paddle;
        float xp;
        if (p->type == 2)
            xp = (float)(p->x_centre +
                         0.5f * (1.0f + (z1 - p->swl) / (double)(p->flap_length + p->swl)) * p->stroke);
        else if (p->type == 3)
            xp = p->x_start_file;
        else
            xp = p->x_centre;
        if (!(x1 > xp + 0.5f * dx))
            return 1;
    } else if (g->c->has_wedge) {
        const struct gen_wedge_shape *w = &g->wedge;
        if (x1 >= w->x_start - 0.25f * dx && x1 <= w->x_finish + 0.25f * dx &&
            z1 <= w->top + 0.5f * dz)
            return 1;
    }
    if (excluded_by_trapezoid(g, x1, z1))
        return 1;
    for (size_t b = 0; b < g->nbodies; b++)
        if (inside_body(g, &g->bodies[b], x1, z1))
            return 1;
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

int gen_fill(struct gen *g, const struct case_fill *f, float beta)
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
    const float tb = tanf(beta);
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
            if (excluded(g, x1, z1))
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

/* The beach's solitary wave (GENERATOR_SPEC.md §5.11.4), as the legacy
 * builds it: it reads h before h is set (h = 0), so it makes at most the
 * row at ZMin, with the wave's speed and its own hydrostatic level. */
int gen_solitary_wave(struct gen *g, const struct case_solitary_wave *w)
{
    const double dx = g->dx, dz = g->dz;
    const float d = w->depth, a = w->amplitude;
    const float vlong = sqrtf(0.75f * (d * d * d) / a);
    const int nini = (int)lround(w->xmin / dx), nend = (int)lround(w->xmax / dx);
    const float h_during_generation = 0.0f;
    const double zzmax = g->fill_zmax; /* the last fill region's top */
    for (int i = nini; i <= nend; i++) {
        const float x = (float)(i * dx);
        const float alt = a / (coshf((x - w->x_crest) / vlong) * coshf((x - w->x_crest) / vlong));
        const float vx = alt * sqrtf(9.81f / d);
        const double hh = d + alt;
        const int lini = (int)lround(w->zmin / dz), lend = (int)lround(h_during_generation / dz);
        for (int k = lini; k <= lend; k++) {
            if (emit_fluid(g, w->xmin + (i - nini) * dx, w->zmin + (k - lini) * dz, vx, 0, hh))
                return -1;
            const double xb = w->xmin + (i - nini + 0.5f) * dx, zb = w->zmin + (k - lini + 0.5f) * dz;
            if (xb <= 1.01f * w->xmax && zb <= 1.01f * zzmax && emit_fluid(g, xb, zb, vx, 0, hh))
                return -1;
        }
    }
    /* the boundary-pressure box takes the wave's extents */
    g->fill_xmin = w->xmin;
    g->fill_xmax = w->xmax;
    g->fill_zmin = w->zmin;
    return 0;
}
