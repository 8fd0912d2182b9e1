/* Generation in the legacy order (GENERATOR_SPEC.md §5.1): fixed
 * boundaries (container, walls, obstacles), moving boundaries (wavemakers,
 * gates), floating bodies, then fluid. */
#include <string.h>

#include "gen.h"

static enum sph_status unsupported(const struct sph_case *c, int line, const char *feature,
                                   struct sph_err *err)
{
    return sph_fail(err, SPH_EINPUT, "%s:%d: %s is not supported yet", c->source, line, feature);
}

enum sph_status gen_check_supported(const struct sph_case *c, struct sph_err *err)
{
    if (c->geometry == GEOM_BEACH)
        return unsupported(c, c->line.geometry, "beach geometry", err);
    if (c->geometry == GEOM_EXTERNAL)
        return unsupported(c, c->line.geometry, "external (complex) geometry", err);
    if (c->wavemakers.n)
        return unsupported(c, c->wavemakers.v[0].line, "a paddle wavemaker", err);
    if (c->has_wedge)
        return unsupported(c, c->wedge.line, "a sliding wedge", err);
    if (c->bodies.n)
        return unsupported(c, c->bodies.v[0].line, "a floating body", err);
    return SPH_OK;
}

#define OOM(err) sph_fail(err, SPH_EFAIL, "out of memory while generating particles")

enum sph_status gen_run(struct gen *g, const struct sph_case *c, struct sph_err *err)
{
    memset(g, 0, sizeof *g);
    g->c = c;
    enum sph_status st = gen_check_supported(c, err);
    if (st)
        return st;
    gen_derive(g);
    g->obstacle_file.flag = c->obstacle_answer;
    g->gate_file.flag = c->gate_answer;

    if (gen_container(g))
        return OOM(err);
    for (size_t i = 0; i < c->walls.n; i++)
        if (gen_wall(g, &c->walls.v[i]))
            return OOM(err);
    for (size_t i = 0; i < c->obstacles.n; i++) {
        const struct case_obstacle *o = &c->obstacles.v[i];
        if (o->shape == OBST_RECT ? gen_obstacle_rect(g, o) : gen_obstacle_trapezoid(g, o))
            return OOM(err);
    }
    g->nbf = (int)g->p.n;
    for (size_t i = 0; i < c->gates.n; i++)
        if (gen_gate(g, &c->gates.v[i]))
            return OOM(err);
    g->nbfm = (int)g->p.n;
    g->nb = (int)g->p.n;

    int rc = 0;
    if (c->initial == INIT_FILL) {
        for (size_t i = 0; i < c->fills.n && !rc; i++)
            rc = gen_fill(g, &c->fills.v[i]);
    } else if (c->initial == INIT_SET) {
        rc = gen_set(g);
    } else {
        rc = gen_drop(g);
    }
    if (rc)
        return OOM(err);
    gen_boundary_state(g);
    return SPH_OK;
}
