/* The sliding wedge of a beach (GENERATOR_SPEC.md §4.6, §5.8): its
 * seaward vertical face and its top, on the wedge's own spacing. The
 * block sits on the slope with its top bigDelta above the still water. */
#include <math.h>

#include "gen.h"

int gen_wedge(struct gen *g, const struct case_wedge *w)
{
    const struct sph_case *c = g->c;
    const double dxw = w->dxw, dzw = w->dzw;
    const int bc = c->boundary;
    struct gen_wedge_shape *s = &g->wedge;
    s->bed_slope = tanf(g->beta);
    const float x_beach_start = (float)(((int)(c->flat_length / g->dx) + 1) * g->dx);
    const float shoreline = x_beach_start + c->h_swl / s->bed_slope;
    s->top = c->h_swl + w->big_delta;
    s->x_start = shoreline - (w->height - w->big_delta) / s->bed_slope;
    s->x_finish = s->x_start + w->length;
    const float z_start = (s->x_start - x_beach_start) * s->bed_slope;
    g->wedge_first = (int)g->p.n + 1;

    /* face 3, vertical, at the first wedge column seaward of the block */
    const double x1 = (double)(float)((int)(s->x_start / dxw) + 1) * dxw;
    const int ls = (int)(z_start / dzw) + 1, lf = (int)(s->top / dzw) + 1;
    for (int k = ls; k <= lf; k++) {
        const double z1 = k * dzw;
        int nn = gen_emit(g, x1, z1, 0, 0);
        if (!nn)
            return -1;
        if (bc == 1)
            gen_link_along(g, nn, k == ls, k == lf, 1);
        else if (!gen_emit(g, x1 + 0.5f * dxw, z1 + 0.5f * dzw, 0, 0))
            return -1;
    }
    /* face 4, the top. The legacy tests the vertical face's finished loop
     * counter here instead of the column, so the ends get no end-of-wall
     * pointers (the last one points at the next particle) */
    const int kstale = lf >= ls ? lf + 1 : ls;
    const double z1 = ((int)(s->top / dzw) + 1) * dzw;
    const int ns = (int)(s->x_start / dxw) + 1, nf = (int)(s->x_finish / dxw) + 1;
    for (int i = ns; i <= nf; i++) {
        const double x = i * dxw;
        int nn = gen_emit(g, x, z1, 0, 0);
        if (!nn)
            return -1;
        if (bc == 1)
            gen_link_along(g, nn, kstale == ns, kstale == nf, 1);
        else if (!gen_emit(g, x + 0.5f * dxw, z1 + 0.5f * dzw, 0, 0))
            return -1;
    }
    g->wedge_last = (int)g->p.n;
    return 0;
}
