/* Floating bodies (GENERATOR_SPEC.md §4.5, §5.9, §5.10): the outline of a
 * square or an antifer block, one layer of particles walked clockwise
 * from the bottom left, rotated to the body's angle and moving with its
 * rigid-body velocity; and the body's block of Floating_Bodies.txt. The
 * walk accumulates x and z in single precision, as the legacy does, so
 * the particles land where its particles land. */
#include <math.h>

#include "gen.h"
#include "sph_array.h"

struct walk {
    struct gen *g;
    const struct case_body *b;
    float cx, cz;   /* rotation centre */
    float xcg, zcg; /* centre of gravity, for the velocities */
    float angle;
};

static int put(struct walk *w, float x, float z)
{
    const float dxb = x - w->cx, dzb = z - w->cz;
    const float xpt = dxb * cosf(w->angle) - dzb * sinf(w->angle);
    const float zpt = dxb * sinf(w->angle) + dzb * cosf(w->angle);
    const double x1 = (double)(w->cx + xpt), z1 = (double)(w->cz + zpt);
    const float u1 = (float)(w->b->u - w->b->omega * (z1 - w->zcg));
    const float w1 = (float)(w->b->w + w->b->omega * (x1 - w->xcg));
    int nn = gen_emit(w->g, x1, z1, u1, w1);
    if (!nn)
        return -1;
    if (w->g->c->boundary == 1)
        gen_link(w->g, nn, nn - 1, nn + 1);
    return 0;
}

/* One side of the outline: n steps of (sx, sz) from (*x, *z), a particle
 * after each (only where x > *clip, when clip is given). The accumulators
 * are single precision, as the legacy's; a step is added in double and
 * rounded once, which for a float step is the float sum itself. Each side
 * ends as a wall of its own: its first particle mirrors the next, its last
 * the previous (the legacy's fix-up after each side). */
static int side(struct walk *w, int n, float *x, float *z, double sx, double sz, const float *clip)
{
    struct gen *g = w->g;
    const int first = (int)g->p.n + 1;
    for (int k = 0; k < n; k++) {
        *x = (float)(*x + sx);
        *z = (float)(*z + sz);
        if ((!clip || *x > *clip) && put(w, *x, *z))
            return -1;
    }
    const int last = (int)g->p.n;
    if (g->c->boundary == 1) {
        if ((size_t)first <= g->p.n)
            gen_link(g, first, first, first + 1);
        if (last >= 1)
            gen_link(g, last, last - 1, last);
    }
    return 0;
}

static int square(struct gen *g, const struct case_body *b, struct gen_body_shape *s,
                  struct sph_body_block *k)
{
    const double dx = g->dx, dz = g->dz;
    const float xd = b->xdim, zd = b->zdim;
    k->density = g->rho0 * b->specific_weight;
    k->mass = k->density * (xd * zd);
    k->inertia = k->mass * (xd * xd + zd * zd) / 12.0f;
    k->xc = b->x_bottom_left + 0.5f * xd;
    k->zc = b->z_bottom_left + 0.5f * zd;
    k->xc = k->xc + b->x_cog_shift;
    k->zc = k->zc + b->z_cog_shift;
    k->inertia = k->inertia + k->mass * (b->x_cog_shift * b->x_cog_shift + b->z_cog_shift * b->z_cog_shift);
    k->xdim = xd;
    k->zdim = zd;
    s->xc = k->xc;
    s->zc = k->zc;
    s->xdim = xd;
    s->zdim = zd;

    const float xmin = b->x_bottom_left, zmin = b->z_bottom_left;
    const int ns = (int)lround(xmin / dx) + 1, nf = (int)lround((xmin + xd) / dx) + 1;
    const int ls = (int)lround(zmin / dz) + 1, lf = (int)lround((zmin + zd) / dz) + 1;
    struct walk w = {.g = g, .b = b, .cx = k->xc, .cz = k->zc, .xcg = k->xc, .zcg = k->zc,
                     .angle = s->angle};
    float x = (float)((ns - 1) * dx), z = (float)((ls - 1) * dz);
    if (z < zmin)
        z = zmin;
    z = (float)(z - dz);
    const int rows = lf - ls + 1, cols = nf - ns + 1;
    if (side(&w, rows, &x, &z, 0, dz, NULL)) /* up the left side */
        return -1;
    x = (float)(x - dx);
    if (side(&w, cols, &x, &z, dx, 0, NULL)) /* along the top */
        return -1;
    z = (float)(z + dz);
    if (side(&w, rows, &x, &z, 0, -dz, NULL)) /* down the right side */
        return -1;
    x = (float)(x + dx);
    return side(&w, cols, &x, &z, -dx, 0, NULL); /* back along the bottom */
}

static int antifer(struct gen *g, const struct case_body *b, struct gen_body_shape *s,
                   struct sph_body_block *k)
{
    const double dx = g->dx, dz = g->dz;
    float bot = b->antifer_bottom, top = b->antifer_top, hgt = b->antifer_height;
    s->height_ratio = hgt / bot;
    s->x_ratio = 0.5f * (1.0f - top / bot);
    /* the file gets the sizes as entered; the outline is snapped to the grid */
    k->xdim = bot;
    k->zdim = hgt;
    float xmin = b->x_bottom_left, zmin = b->z_bottom_left;
    const int nst = (int)lround((xmin + s->x_ratio * bot) / dx);
    const int nft = (int)lround((xmin + k->xdim - s->x_ratio * bot) / dx);
    const int nsb = (int)lround(xmin / dx), nfb = (int)lround((xmin + bot) / dx);
    const int ls = (int)lround(zmin / dz), lf = (int)lround((zmin + hgt) / dz);
    bot = (float)((nfb - nsb) * dx);
    top = (float)((nft - nst) * dx);
    hgt = (float)((lf - ls) * dz);
    xmin = (float)(nsb * dx);
    zmin = (float)(ls * dz);

    k->density = g->rho0 * b->specific_weight;
    k->mass = k->density * 0.5f * hgt * (bot + top);
    const float a = top, bb = bot, h = hgt;
    const float a2 = a * a, b2 = bb * bb, h2 = h * h, ab = a * bb;
    k->inertia = k->density *
                 (16.f * h2 * ab + 4.f * h2 * b2 + 4.f * h2 * a2 + 3.f * a2 * a2 + 6.f * a2 * b2 +
                  6.f * ab * a + 6.f * ab * bb + 3.f * b2 * b2) /
                 (144.0f * (a + bb));
    const float zratio = (2.0f * top + bot) / (3.0f * (bot + top));
    const float xcg = 0.5f * bot, zcg = hgt * zratio;
    k->xc = xmin + xcg * cosf(s->angle) - zcg * sinf(s->angle);
    k->zc = zmin + xcg * sinf(s->angle) + zcg * cosf(s->angle);
    k->xc = k->xc + b->x_cog_shift;
    k->zc = k->zc + b->z_cog_shift;
    k->inertia = k->inertia + k->mass * (b->x_cog_shift * b->x_cog_shift + b->z_cog_shift * b->z_cog_shift);
    s->xc = k->xc;
    s->zc = k->zc;
    s->xmin = xmin;
    s->zmin = zmin;
    s->bottom = bot;
    s->height = hgt;

    /* the flanks lean by this much per row */
    const float dxs = s->x_ratio * bot / (float)(lf - ls);
    struct walk w = {.g = g, .b = b, .cx = xmin, .cz = zmin, .xcg = k->xc, .zcg = k->zc,
                     .angle = s->angle};
    float x = (float)(nsb * dx - dxs), z = (float)((ls - 1) * dz);
    const int rows = lf - ls + 1;
    if (side(&w, rows, &x, &z, dxs, dz, NULL)) /* up the left flank */
        return -1;
    x = (float)(x - dx);
    if (side(&w, nft - nst + 1, &x, &z, dx, 0, NULL)) /* along the top */
        return -1;
    x = x - dxs;
    z = (float)(z + dz);
    if (side(&w, rows, &x, &z, dxs, -dz, NULL)) /* down the right flank */
        return -1;
    /* back along the bottom, short of the first corner */
    x = (float)(x + dx);
    return side(&w, nfb - nsb + 1, &x, &z, -dx, 0, &xmin);
}

int gen_body(struct gen *g, const struct case_body *b)
{
    struct gen_body_shape *s = SPH_PUSH(g->bodies, g->nbodies, g->bodies_cap);
    struct sph_body_block *k =
        s ? SPH_PUSH(g->bodies_file.bodies, g->bodies_file.n, g->bodies_cap_file) : NULL;
    if (!k)
        return -1;
    s->type = b->type;
    float angle = b->angle_deg;
    if (angle > 180.0f)
        angle = angle - 360.0f;
    s->angle = angle * g->pi / 180.0f;
    k->number = (int)g->bodies_file.n;
    k->specific_weight = b->specific_weight;
    k->friction = b->friction;
    k->u = b->u;
    k->w = b->w;
    k->omega = b->omega;
    if ((b->type == BODY_SQUARE ? square : antifer)(g, b, s, k))
        return -1;
    k->last = (int)g->p.n;
    return 0;
}
