/* Checks of the generated particles before anything is written. The
 * legacy generates a case with no fluid or with particles outside its box
 * without a word, and sphgen generates the same files; it warns of them,
 * and of particles that coincide (what the legacy's position_check warns
 * of, pair by pair), summed up with the record that made them. */
#include <math.h>
#include <stdlib.h>

#include "gen.h"

static void no_fluid(const struct gen *g, FILE *warnings)
{
    const struct sph_case *c = g->c;
    const int line = c->line.initial ? c->line.initial : c->line.geometry;
    fprintf(warnings,
            "%s:%d: warning: initial fluid: no fluid particle was placed (%d boundary "
            "particles): sphsolve has nothing to move\n",
            c->source, line, g->nb);
}

static void outside(const struct gen *g, FILE *warnings)
{
    const struct sph_case *c = g->c;
    /* the legacy's outer layer lies half a spacing outside the wall, and
     * the wall up to half a spacing outside the box (N = nint(LX/dx));
     * more boundary layers (domain.boundary_layers) half a spacing each */
    const double out = c->boundary_layers > 2 ? 0.5 * c->boundary_layers : 1.0;
    const double f = out + 0.01;
    const double xlo = -f * g->dx, xhi = c->lx + f * g->dx;
    const double zlo = -f * g->dz, zhi = c->lz + f * g->dz;
    const double ylo = -f * g->dy, yhi = c->ly + f * g->dy;
    size_t count = 0;
    int first = 0;
    for (size_t i = 0; i < g->p.n; i++)
        if (!(g->p.x[i] >= xlo && g->p.x[i] <= xhi && g->p.z[i] >= zlo && g->p.z[i] <= zhi &&
              (g->dim != 3 || (g->p.y[i] >= ylo && g->p.y[i] <= yhi))) &&
            !count++)
            first = (int)i + 1;
    if (!count)
        return;
    const struct gen_source *s = gen_source_of(g, first);
    if (g->dim == 3)
        fprintf(warnings,
                "%s:%d: warning: %s: %zu particle(s) outside the box [0, %.9g] x [0, %.9g] x "
                "[0, %.9g] (by more than %g spacing%s), the first: %d at (%.9g, %.9g, %.9g)\n",
                c->source, s->line, s->what, count, (double)c->lx, (double)c->ly, (double)c->lz,
                out, out == 1.0 ? "" : "s",
                first, g->p.x[first - 1], g->p.y[first - 1], g->p.z[first - 1]);
    else
        fprintf(warnings,
                "%s:%d: warning: %s: %zu particle(s) outside the box [0, %.9g] x [0, %.9g] (by "
                "more than %g spacing%s), the first: %d at (%.9g, %.9g)\n",
                c->source, s->line, s->what, count, (double)c->lx, (double)c->lz, out,
                out == 1.0 ? "" : "s", first,
                g->p.x[first - 1], g->p.z[first - 1]);
}

/* pairs closer than a tenth of the spacing in both x and z */
static void coincident(const struct gen *g, FILE *warnings)
{
    const struct gen_particles *p = &g->p;
    const size_t n = p->n;
    if (!warnings || n < 2)
        return;
    const double dx = g->dx, dz = g->dz;
    /* in 3D the cells are boxes; in 2D one layer (y = 0 everywhere) */
    const int d3 = g->dim == 3;
    const double dy = d3 ? g->dy : 1.0;
    double x0 = p->x[0], x1 = p->x[0], z0 = p->z[0], z1 = p->z[0], y0 = p->y[0], y1 = p->y[0];
    for (size_t i = 1; i < n; i++) {
        x0 = fmin(x0, p->x[i]);
        x1 = fmax(x1, p->x[i]);
        z0 = fmin(z0, p->z[i]);
        z1 = fmax(z1, p->z[i]);
        y0 = fmin(y0, p->y[i]);
        y1 = fmax(y1, p->y[i]);
    }
    /* cells one spacing wide: a close pair lies in one cell or two
     * neighbouring ones */
    const double nxd = floor((x1 - x0) / dx) + 1, nzd = floor((z1 - z0) / dz) + 1;
    const double nyd = d3 ? floor((y1 - y0) / dy) + 1 : 1;
    if (!(nxd * nzd * nyd < 4.0 * (double)n + 1024)) /* a sparse case: too many cells to bother */
        return;
    const size_t nx = (size_t)nxd, nz = (size_t)nzd, ny = (size_t)nyd, ncell = nx * nz * ny;
    size_t *start = calloc(ncell + 1, sizeof *start), *order = malloc(n * sizeof *order);
    size_t *cell = malloc(n * sizeof *cell);
    if (!start || !order || !cell)
        goto done;
    for (size_t i = 0; i < n; i++) {
        size_t cx = (size_t)((p->x[i] - x0) / dx), cz = (size_t)((p->z[i] - z0) / dz);
        size_t cy = d3 ? (size_t)((p->y[i] - y0) / dy) : 0;
        cell[i] = ((cy < ny ? cy : ny - 1) * nz + (cz < nz ? cz : nz - 1)) * nx +
                  (cx < nx ? cx : nx - 1);
        start[cell[i] + 1]++;
    }
    for (size_t k = 0; k < ncell; k++)
        start[k + 1] += start[k];
    {
        size_t *fill = malloc(ncell * sizeof *fill);
        if (!fill)
            goto done;
        for (size_t k = 0; k < ncell; k++)
            fill[k] = start[k];
        for (size_t i = 0; i < n; i++)
            order[fill[cell[i]]++] = i;
        free(fill);
    }
    size_t pairs = 0, overlaps = 0;
    int first_a = 0, first_b = 0, overlap_body = 0, overlap_wall = 0;
    for (size_t i = 0; i < n; i++) {
        const size_t cx = cell[i] % nx, cz = cell[i] / nx % nz, cy = cell[i] / nx / nz;
        for (size_t ky = cy ? cy - 1 : 0; ky <= cy + 1 && ky < ny; ky++)
            for (size_t kz = cz ? cz - 1 : 0; kz <= cz + 1 && kz < nz; kz++)
                for (size_t kx = cx ? cx - 1 : 0; kx <= cx + 1 && kx < nx; kx++) {
                    const size_t k = (ky * nz + kz) * nx + kx;
                    for (size_t m = start[k]; m < start[k + 1]; m++) {
                        const size_t j = order[m];
                        if (j <= i)
                            continue;
                        const double ax = fabs(p->x[j] - p->x[i]), az = fabs(p->z[j] - p->z[i]);
                        if (d3 && fabs(p->y[j] - p->y[i]) >= 0.1 * dy)
                            continue;
                        /* a floating body's particle within half a spacing of
                         * a wall's or an obstacle's: the body overlaps it */
                        const int bi = (int)i >= g->nbfm && (int)i < g->nb, bj = (int)j >= g->nbfm && (int)j < g->nb;
                        if (ax < 0.5 * dx && az < 0.5 * dz && bi != bj &&
                            (int)(bi ? j : i) < g->nbfm && !overlaps++)
                            overlap_body = (int)(bi ? i : j) + 1, overlap_wall = (int)(bi ? j : i) + 1;
                        if (ax >= 0.1 * dx || az >= 0.1 * dz)
                            continue;
                        if (!pairs++) {
                            first_a = (int)i + 1;
                            first_b = (int)j + 1;
                        }
                    }
                }
    }
    if (pairs) {
        const struct gen_source *a = gen_source_of(g, first_a), *b = gen_source_of(g, first_b);
        fprintf(warnings,
                "%s: warning: %zu pair(s) of particles closer than a tenth of the spacing "
                "(the legacy's position_check warns of each), the first: %d (%s, line %d) and "
                "%d (%s, line %d) at (%.9g, %.9g)\n",
                g->c->source, pairs, first_a, a->what, a->line, first_b, b->what, b->line,
                p->x[first_a - 1], p->z[first_a - 1]);
    }
    if (overlaps) {
        const struct gen_source *a = gen_source_of(g, overlap_body), *b = gen_source_of(g, overlap_wall);
        fprintf(warnings,
                "%s:%d: warning: floating body: it overlaps the %s of line %d (%zu particle "
                "pair(s) within half a spacing, the first: %d and %d at (%.9g, %.9g))\n",
                g->c->source, a->line, b->what, b->line, overlaps, overlap_body, overlap_wall,
                p->x[overlap_body - 1], p->z[overlap_body - 1]);
    }
done:
    free(start);
    free(order);
    free(cell);
}

enum sph_status gen_check_result(const struct gen *g, FILE *warnings, struct sph_err *err)
{
    (void)err;
    if (!warnings)
        return SPH_OK;
    if (g->p.n == (size_t)g->nb)
        no_fluid(g, warnings);
    if (g->c->geometry != GEOM_EXTERNAL)
        outside(g, warnings);
    coincident(g, warnings);
    return SPH_OK;
}
