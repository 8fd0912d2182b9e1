/* Refusing, before anything is generated, a case too big to generate: an
 * estimate of its particle count from its extents (an upper bound up to
 * lattice rounding), against what the legacy files can count, the memory
 * sphgen needs and the disk IPART needs. */
#include <limits.h>
#include <math.h>

#include "gen.h"
#include "sph_resources.h"

/* sphgen's bytes per particle: its arrays (44) and the files held in
 * memory until all are complete (an IPART row is 113 bytes); measured:
 * 153 at 43 M particles */
#define GEN_BYTES_PER_PARTICLE 170.0
#define IPART_ROW_BYTES 113.0
#define PI 3.14159265358979323846

/* points at spacing d along a length */
static double along(double len, double d) { return len > 0 ? len / d + 1 : 1; }

/* the part of [a, b] inside [0, len] */
static double clipped(double a, double b, double len)
{
    double lo = a > 0 ? a : 0, hi = b < len ? b : len;
    return hi - lo;
}

/* a fill region: its rows start at the floor whatever ZMin says */
static double region(const struct sph_case *c, const struct case_fill *f)
{
    const double per_cell = c->lattice == 2 ? 2 : 1;
    return per_cell * along(clipped(f->xmin, f->xmax, c->lx), c->dx) *
           along(clipped(0, f->zmax, c->lz), c->dz);
}

double gen_estimate_particles(const struct sph_case *c)
{
    if (c->geometry == GEOM_EXTERNAL) /* INI_POS_VEL says, and is read already */
        return c->external.np;
    const double dx = c->dx, dz = c->dz, lx = c->lx, lz = c->lz;
    const double per_cell = c->lattice == 2 ? 2 : 1;
    /* the container: two layers round the box */
    double n = 2 * (2 * along(lx, dx) + 2 * along(lz, dz));
    for (size_t i = 0; i < c->walls.n; i++)
        n += 2 * along(c->walls.v[i].ztop, dz);
    for (size_t i = 0; i < c->gates.n; i++)
        n += 2 * along(c->gates.v[i].zmax - c->gates.v[i].zmin, dz);
    for (size_t i = 0; i < c->obstacles.n; i++) {
        const struct case_obstacle *o = &c->obstacles.v[i];
        const double k = o->ndens > 0 ? o->ndens : 1;
        const double ox = along(o->xmax - o->xmin, dx / k), oz = along(o->zmax - o->zmin, dz / k);
        n += o->shape == OBST_RECT && o->kind == 1 ? ox * oz : 4 * (ox + oz);
        if (o->shape != OBST_RECT) /* a trapezoid: its outline within the box */
            n += 4 * (along(lx, dx) + along(lz, dz));
    }
    for (size_t i = 0; i < c->wavemakers.n; i++)
        n += 2 * along(c->wavemakers.v[i].zmax - c->wavemakers.v[i].zmin, dz);
    for (size_t i = 0; i < c->bodies.n; i++) { /* the outline, each corner twice */
        const struct case_body *b = &c->bodies.v[i];
        const double w = b->type == BODY_SQUARE ? b->xdim : b->antifer_bottom;
        const double h = b->type == BODY_SQUARE ? b->zdim : b->antifer_height;
        n += 2 * (along(w, dx) + 1) + 2 * (along(h, dz) + 1);
    }
    if (c->has_wedge)
        n += 2 * (along(c->wedge.length, c->wedge.dxw) + along(c->h_swl + c->wedge.big_delta, c->wedge.dzw) + 2);
    /* regions may overlap: never more fluid than the box holds */
    const double box = per_cell * along(lx, dx) * along(lz, dz);
    if (c->geometry == GEOM_BEACH) {
        double fluid = 0;
        if (c->fill_flat == 1)
            fluid += region(c, &c->beach_flat);
        if (c->fill_slope == 1)
            fluid += region(c, &c->beach_slope);
        if (c->add_wave == 1)
            fluid += 2 * along(c->wave.xmax - c->wave.xmin, dx);
        n += fluid < box ? fluid : box;
    } else if (c->initial == INIT_FILL) {
        double fluid = 0;
        for (size_t i = 0; i < c->fills.n; i++)
            fluid += region(c, &c->fills.v[i]);
        n += fluid < box ? fluid : box;
    } else if (c->initial == INIT_SET) {
        n += (double)c->set_particles.n;
    } else {
        const double r = c->drop.radius;
        n += per_cell * (PI * r * r / (dx * dz) + 2 * PI * r / (dx < dz ? dx : dz) + 1);
    }
    return n;
}

enum sph_status gen_check_size(const struct sph_case *c, const char *outdir, struct sph_err *err)
{
    const double n = gen_estimate_particles(c);
    char need[32], have[32];
    if (!(n <= (double)INT_MAX))
        return sph_fail(err, SPH_EINPUT, "%s:%d: spacing dx = %g, dz = %g: the case would have "
                        "about %.3g particles, more than the %d the legacy files (np) can count",
                        c->source, c->line.spacing, c->dx, c->dz, n, INT_MAX);
    const double mem = n * GEN_BYTES_PER_PARTICLE, avail = sph_memory_available();
    if (mem > avail)
        return sph_fail(err, SPH_EINPUT, "%s:%d: spacing dx = %g, dz = %g: the case would have "
                        "about %.3g particles; generating them needs about %s of memory, %s are "
                        "available", c->source, c->line.spacing, c->dx, c->dz, n,
                        sph_bytes(need, sizeof need, mem), sph_bytes(have, sizeof have, avail));
    const double disk = n * IPART_ROW_BYTES, room = sph_disk_free(outdir);
    if (disk > room)
        return sph_fail(err, SPH_EINPUT, "%s:%d: spacing dx = %g, dz = %g: the case would have "
                        "about %.3g particles; IPART alone takes about %s, %s are free in %s",
                        c->source, c->line.spacing, c->dx, c->dz, n,
                        sph_bytes(need, sizeof need, disk), sph_bytes(have, sizeof have, room),
                        outdir);
    return SPH_OK;
}
