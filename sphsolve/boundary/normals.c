#include "normals.h"

#include <stdlib.h>

enum sph_status normals_init(struct sph_run *run, const int *prev, const int *next,
                             struct sph_err *err)
{
    struct sph_walls *w = &run->walls;
    const size_t n = (size_t)run->par.nb;
    normals_free(run);
    sph_real **f[] = {&w->xn, &w->zn, &w->xt, &w->zt, &w->d_prev, &w->d_next};
    for (size_t a = 0; a < sizeof f / sizeof f[0]; a++)
        if (!(*f[a] = calloc(n ? n : 1, sizeof **f[a])))
            goto oom;
    if (!(w->prev = malloc((n ? n : 1) * sizeof *w->prev)) ||
        !(w->next = malloc((n ? n : 1) * sizeof *w->next)))
        goto oom;
    for (size_t i = 0; i < n; i++) {
        w->prev[i] = prev[i];
        w->next[i] = next[i];
    }
    w->n = n;
    normals_update(run, 0, n);
    return SPH_OK;
oom:
    normals_free(run);
    return sph_fail(err, SPH_EFAIL, "out of memory for the walls of %zu boundary particles", n);
}

void normals_free(struct sph_run *run)
{
    struct sph_walls *w = &run->walls;
    free(w->xn);
    free(w->zn);
    free(w->xt);
    free(w->zt);
    free(w->d_prev);
    free(w->d_next);
    free(w->prev);
    free(w->next);
    *w = (struct sph_walls){0};
}

void normals_update(struct sph_run *run, size_t first, size_t last)
{
    struct sph_walls *w = &run->walls;
    const struct sph_particles *p = &run->p;
    const sph_real tiny = run->par.h * R(1.0e-3);
    for (size_t i = first; i < last && i < w->n; i++) {
        /* the walls are in case order; the particles in storage order */
        const size_t im = (size_t)w->prev[i], ip = (size_t)w->next[i];
        const size_t si = (size_t)p->slot[i], sm = (size_t)p->slot[im], sp = (size_t)p->slot[ip];
        /* in working precision throughout, positions included (the
         * legacy's locals are default reals whatever its position kind) */
        const sph_real xi = (sph_real)p->x[si], zi = (sph_real)p->z[si];
        const sph_real xm = (sph_real)p->x[sm], zm = (sph_real)p->z[sm];
        const sph_real xq = (sph_real)p->x[sp], zq = (sph_real)p->z[sp];
        sph_real xp, zp, xn, zn; /* the previous and the next point */
        if (ip == i) {           /* the end of a wall: mirror the previous point */
            xp = xm;
            zp = zm;
            xn = xi + (xi - xm);
            zn = zi + (zi - zm);
        } else if (im == i) { /* the start: mirror the next point */
            xn = xq;
            zn = zq;
            xp = xi - (xq - xi);
            zp = zi - (zq - zi);
        } else {
            xp = xm;
            zp = zm;
            xn = xq;
            zn = zq;
        }
        const sph_real fx = xn - xi, fz = zn - zi;
        const sph_real bx = xi - xp, bz = zi - zp;
        const sph_real dx = fx + bx, dz = fz + bz;
        const sph_real rb = r_sqrt(dx * dx + dz * dz);
        /* a particle alone on its wall has no direction: no wall force
         * (the legacy divides by 0) */
        w->xn[i] = rb > 0 ? -dz / rb : R(0.0);
        w->zn[i] = rb > 0 ? dx / rb : R(0.0);
        w->xt[i] = w->zn[i];
        w->zt[i] = -w->xn[i];
        const sph_real back = r_sqrt(bx * bx + bz * bz), fwd = r_sqrt(fx * fx + fz * fz);
        w->d_prev[i] = back > 0 ? back : tiny;
        w->d_next[i] = fwd > 0 ? fwd : tiny;
    }
}
