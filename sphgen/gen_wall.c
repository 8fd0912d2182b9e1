/* An internal wall of a box: a column at Xwall from the floor to Zwall,
 * with the staggered layer interleaved (GENERATOR_SPEC.md §5.3). */
#include <math.h>

#include "gen.h"

int gen_wall(struct gen *g, const struct case_wall *w)
{
    int lend = (int)lround(w->ztop / g->dz);
    float hk = (float)(w->x * tanf(g->beta));
    int lini = (int)lround(hk / g->dz);
    for (int k = lini; k <= lend; k++) {
        if (!gen_emit(g, w->x, k * g->dz, 0, 0))
            return -1;
        if ((k + 0.5f) * g->dz <= w->ztop &&
            !gen_emit(g, w->x + 0.5f * g->dx, (k + 0.5f) * g->dz, 0, 0))
            return -1;
    }
    return 0;
}
