/* Wall normals of repulsive boundary particles (GENERATOR_SPEC.md §5.12):
 * the chord from the previous to the next particle along the wall, turned
 * by +90 degrees, in single precision. */
#include <math.h>

#include "gen.h"

/* neighbours of a particle the generators left without pointers */
static void default_links(const struct gen *g, int i, int *im, int *ip)
{
    if (i == 1) {
        *im = i;
        *ip = i + 1;
    } else if (i == g->nbf) {
        *im = i - 1;
        *ip = i;
    } else if (i == g->nbf + 1) {
        *im = i;
        *ip = i + 1;
    } else if (i == g->nb) {
        *im = i - 1;
        *ip = i;
    } else {
        *im = i - 1;
        *ip = i + 1;
    }
}

void gen_normals(const struct gen *g, struct sph_normal *rows)
{
    const double *xp = g->p.x, *zp = g->p.z;
    for (int i = 1; i <= g->nb; i++) {
        int im = g->p.prev[i - 1], ip = g->p.next[i - 1];
        if (im == 0 && ip == 0)
            default_links(g, i, &im, &ip);
        /* a pointer past the particles (a wall of one particle at the very
         * end) would read outside the arrays: mirror instead */
        if (im < 1 || (size_t)im > g->p.n)
            im = i;
        if (ip < 1 || (size_t)ip > g->p.n)
            ip = i;
        /* 1-based indices into 0-based arrays */
#define X(k) xp[(k) - 1]
#define Z(k) zp[(k) - 1]
        float xi = (float)X(i), zi = (float)Z(i);
        float xprev, zprev, xnext, znext;
        if (i == im) { /* first of its wall: mirror the next particle */
            xprev = (float)(X(i) - (X(ip) - X(i)));
            zprev = (float)(Z(i) - (Z(ip) - Z(i)));
            xnext = (float)X(ip);
            znext = (float)Z(ip);
        } else if (i == ip) { /* last of its wall: mirror the previous one */
            xprev = (float)X(im);
            zprev = (float)Z(im);
            xnext = (float)(X(i) + (X(i) - X(im)));
            znext = (float)(Z(i) + (Z(i) - Z(im)));
        } else {
            xprev = (float)X(im);
            zprev = (float)Z(im);
            xnext = (float)X(ip);
            znext = (float)Z(ip);
        }
#undef X
#undef Z
        float dxn = (xnext - xi) + (xi - xprev);
        float dzn = (znext - zi) + (zi - zprev);
        float rb = dxn * dxn + dzn * dzn;
        struct sph_normal *r = &rows[i - 1];
        r->xn = -dzn / sqrtf(rb);
        r->zn = dxn / sqrtf(rb);
        r->index = i;
        r->rank = 0;
        r->prev = im;
        r->next = ip;
        r->x = (float)xp[i - 1];
        r->z = (float)zp[i - 1];
    }
}
