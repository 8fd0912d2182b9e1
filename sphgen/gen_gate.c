/* A gate: a column at x from ZMin to ZMax with its staggered layer
 * interleaved (GENERATOR_SPEC.md §5.7); its particle range goes to the
 * gate file. */
#include <math.h>
#include <stdlib.h>

#include "gen.h"

int gen_gate(struct gen *g, const struct case_gate *gt)
{
    int first = (int)g->p.n + 1;
    int kini = (int)lround(gt->zmin / g->dz), kend = (int)lround(gt->zmax / g->dz);
    for (int k = kini; k <= kend; k++) {
        if (!gen_emit(g, gt->x, k * g->dz, 0, 0))
            return -1;
        if ((k + 0.5f) * g->dz <= gt->zmax &&
            !gen_emit(g, gt->x + 0.5f * g->dx, (k + 0.5f) * g->dz, 0, 0))
            return -1;
    }
    struct sph_gate_file *f = &g->gate_file;
    struct sph_gate_block *b = realloc(f->gates, (f->n + 1) * sizeof *b);
    if (!b)
        return -1;
    f->gates = b;
    b = &f->gates[f->n++];
    b->first = first;
    b->last = (int)g->p.n;
    b->vx = gt->vx;
    b->vz = gt->vz;
    b->t_start = gt->t_start;
    return 0;
}
