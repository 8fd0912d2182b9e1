/* Obstacles: rectangles (sheared into parallelograms by a side slope) and
 * trapezoids (GENERATOR_SPEC.md §5.4, §5.5). Each expression keeps the
 * legacy's float/double mix; the "+ 0.0f" terms are the legacy's y-terms
 * (j*dy*tan(theta), always zero), kept because they turn -0 into +0. */
#include <math.h>
#include <stdlib.h>

#include "gen.h"

static void link(struct gen *g, int nn, int prev, int next)
{
    g->p.prev[nn - 1] = prev;
    g->p.next[nn - 1] = next;
}

static int record_block(struct gen *g, const struct case_obstacle *o, float zinf, float slope)
{
    struct sph_obstacle_file *f = &g->obstacle_file;
    struct sph_obstacle_block *b = realloc(f->obstacles, (f->n + 1) * sizeof *b);
    if (!b)
        return -1;
    f->obstacles = b;
    b = &f->obstacles[f->n++];
    b->xmin = o->xmin;
    b->xmax = o->xmax;
    b->zinf = zinf;
    b->zmax = o->zmax;
    b->slope = slope;
    return 0;
}

int gen_obstacle_rect(struct gen *g, const struct case_obstacle *o)
{
    const float dx1 = (float)(g->dx / o->ndens), dz1 = (float)(g->dz / o->ndens);
    const float slope = o->slope_deg * g->pi / 180;
    float vinv, xtop;
    if (slope == g->pi / 2) {
        vinv = 0;
        xtop = (float)(1.01f * o->xmax);
    } else {
        vinv = 1.0f / tanf(slope);
        int kmax = (int)lround(o->zmax / dz1);
        xtop = (float)(1.01f * (o->xmax + kmax * dx1 * vinv));
    }
    const int nini = (int)lround(o->xmin / dx1), nend = (int)lround(o->xmax / dx1);
    const int i0 = (int)lroundf(g->c->flat_length / dx1);
    const float tb = tanf(g->beta);
    float zinf = 0.0f;
    if (g->c->boundary == 2) {
        for (int i = nini; i <= nend; i++) {
            float hk = (i - i0) * dx1 * tb + 0.0f;
            zinf = (float)fmax(o->zmin, (double)hk);
            int lini = (int)lroundf(zinf / dz1), lend = (int)lround(o->zmax / dz1);
            for (int k = lini; k <= lend; k++) {
                int edge = i == nini || i == nend || k == lini || k == lend;
                if (o->kind == 2 && !edge)
                    continue;
                double xa = o->xmin + (i - nini) * dx1 + (k - lini) * vinv * dx1;
                double za = zinf + (k - lini) * dz1;
                double xb = o->xmin + (i - nini - 0.5f) * dx1 + (k - lini) * vinv * dx1;
                double zb = zinf + (k - lini - 0.5f) * dz1;
                if (!gen_emit(g, xa, (float)za, 0, 0))
                    return -1;
                if (o->kind == 2 || (xb <= xtop && zb <= 1.01f * o->zmax))
                    if (!gen_emit(g, xb, (float)zb, 0, 0))
                        return -1;
            }
        }
    } else {
        /* repulsive boundaries: the four faces of a hollow block, one layer */
        int lini = 0, lend = 0, nn;
        for (int face = 1; face <= 2; face++) {
            int i = face == 1 ? nini : nend;
            float hk = (i - i0) * dx1 * tb + 0.0f;
            zinf = (float)fmax(o->zmin, (double)hk);
            lini = (int)lroundf(zinf / dz1);
            lend = (int)lround(o->zmax / dz1);
            for (int k = lini; k <= lend; k++) {
                nn = gen_emit(g, o->xmin + (i - nini) * dx1 + (k - lini) * vinv * dx1,
                              (double)(k * dz1), 0, 0);
                if (!nn)
                    return -1;
                int first = k == lini, last = k == lend;
                if (face == 1)
                    link(g, nn, first ? nn : nn - 1, first ? nn + 1 : last ? nn : nn + 1);
                else
                    link(g, nn, first ? nn + 1 : last ? nn : nn + 1, first ? nn : nn - 1);
            }
        }
        for (int face = 3; face <= 4; face++) {
            /* the shear still uses the L_ini of face 2, as in the legacy */
            int k = face == 3 ? (int)lround(o->zmin / dz1) : (int)lround(o->zmax / dz1);
            for (int i = nini; i <= nend; i++) {
                nn = gen_emit(g, o->xmin + (i - nini) * dx1 + (k - lini) * vinv * dx1,
                              (double)(k * dz1), 0, 0);
                if (!nn)
                    return -1;
                int first = i == nini, last = i == nend;
                if (face == 3)
                    link(g, nn, first ? nn + 1 : last ? nn : nn + 1, first ? nn : nn - 1);
                else
                    link(g, nn, first ? nn : nn - 1, first ? nn + 1 : last ? nn : nn + 1);
            }
        }
        (void)lend;
    }
    return record_block(g, o, zinf, slope);
}

/* One straight face of a trapezoid on grid columns i0..i1: z rises from za
 * at xa with slope s, or stays at za when flat. */
static int trapezoid_face(struct gen *g, int i0, int i1, float za, float xa, float s, int flat,
                          double *xlast, double *zlast)
{
    int ntemp = (int)g->p.n, nn = 0;
    for (int i = i0; i <= i1; i++) {
        double x1 = i * g->dx;
        double z1 = flat ? (double)za : za + (x1 - xa) * s;
        nn = gen_emit(g, x1, z1, 0, 0);
        if (!nn)
            return -1;
        if (g->c->boundary == 1) {
            if (i == i0)
                link(g, nn, nn, nn + 1);
            else if (i == i1)
                link(g, nn, nn - 1, nn);
            else
                link(g, nn, nn - 1, nn + 1);
        } else if (!gen_emit(g, x1 + 0.5f * g->dx, z1 + 0.5f * g->dz, 0, 0)) {
            return -1;
        }
        *xlast = x1;
        *zlast = z1;
    }
    if (g->c->boundary == 1 && nn) {
        /* the legacy's end-of-face fix-up; it decides single-point faces */
        link(g, ntemp + 1, ntemp + 1, ntemp + 2);
        link(g, nn, nn - 1, nn);
    }
    return 0;
}

int gen_obstacle_trapezoid(struct gen *g, const struct case_obstacle *o)
{
    const float *x = o->tx, *z = o->tz;
    double xl = 0, zl = 0;
    float s1 = (z[1] - z[0]) / (x[1] - x[0]);
    if (trapezoid_face(g, (int)lround(x[0] / g->dx), (int)lround(x[1] / g->dx), z[0], x[0], s1, 0,
                       &xl, &zl))
        return -1;
    float zlast = (float)zl;
    /* flat top at the height the up-slope ended */
    if (trapezoid_face(g, (int)lround(x[1] / g->dx), (int)lround(x[2] / g->dx), zlast, 0.0f, 0.0f, 1,
                       &xl, &zl))
        return -1;
    float xtop = (float)xl;
    float s3 = (z[3] - z[2]) / (x[3] - x[2]);
    return trapezoid_face(g, (int)lround(x[2] / g->dx), (int)lround(x[3] / g->dx), zlast, xtop, s3, 0,
                          &xl, &zl);
}
