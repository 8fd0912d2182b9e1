/* The container of a box: left wall, right wall, bottom
 * (GENERATOR_SPEC.md §5.2). Dynamic boundaries get two staggered layers;
 * repulsive boundaries one layer with neighbour pointers along the wall. */
#include <math.h>

#include "gen.h"

static void link(struct gen *g, int nn, int prev, int next)
{
    g->p.prev[nn - 1] = prev;
    g->p.next[nn - 1] = next;
}

/* x = 0, k = 0..L */
static int left_wall(struct gen *g)
{
    const int N0 = 0, L = g->L;
    if (g->c->boundary == 2) {
        for (int k = 0; k <= L; k++)
            if (!gen_emit(g, N0 * g->dx, k * g->dz, 0, 0))
                return -1;
        for (int k = 0; k <= L; k++)
            if (!gen_emit(g, (N0 - 0.5f) * g->dx, (k - 0.5f) * g->dz, 0, 0))
                return -1;
    } else {
        for (int k = 0; k <= L; k++) {
            int nn = gen_emit(g, 0.0, k * g->dz, 0, 0);
            if (!nn)
                return -1;
            if (k == 0)
                link(g, nn, nn + 1, nn);
            else if (k == L)
                link(g, nn, nn, nn - 1);
            else
                link(g, nn, nn + 1, nn - 1);
        }
    }
    return 0;
}

/* x = N dx, from the floor at x = N dx up to L */
static int right_wall(struct gen *g)
{
    const int N0 = 0, N = g->N, L = g->L;
    float hk = (float)((double)(N - N0) * g->dx * tanf(g->beta));
    int lini = (int)lround(hk / g->dz);
    if (g->c->boundary == 2) {
        for (int k = lini; k <= L; k++)
            if (!gen_emit(g, N * g->dx, k * g->dz, 0, 0))
                return -1;
        for (int k = lini; k <= L; k++)
            if (!gen_emit(g, (N + 0.5f) * g->dx, (k - 0.5f) * g->dz, 0, 0))
                return -1;
    } else {
        for (int k = lini; k <= L; k++) {
            int nn = gen_emit(g, N * g->dx, k * g->dz, 0, 0);
            if (!nn)
                return -1;
            if (k == lini)
                link(g, nn, nn, nn + 1);
            else if (k == L)
                link(g, nn, nn - 1, nn);
            else
                link(g, nn, nn - 1, nn + 1);
        }
    }
    return 0;
}

static int bottom(struct gen *g)
{
    const int N0 = 0, N = g->N;
    const float tb = tanf(g->beta);
    if (g->c->boundary == 2) {
        /* the inner layer leaves out the corners the walls already hold */
        int iend = g->c->periodic[0] == 1 ? N : N - 1;
        for (int i = N0 + 1; i <= iend; i++)
            if (!gen_emit(g, i * g->dx, (i - N0) * g->dx * tb, 0, 0))
                return -1;
        for (int i = N0; i <= N - 1; i++)
            if (!gen_emit(g, (i + 0.5f) * g->dx, (i - N0) * g->dx * tb - 0.5f * g->dz, 0, 0))
                return -1;
    } else {
        for (int i = N0; i <= N; i++) {
            int nn = gen_emit(g, i * g->dx, (i - N0) * g->dx * tb, 0, 0);
            if (!nn)
                return -1;
            if (i == N0)
                link(g, nn, nn, nn + 1);
            else if (i == N)
                link(g, nn, nn - 1, nn);
            else
                link(g, nn, nn - 1, nn + 1);
        }
    }
    return 0;
}

int gen_container(struct gen *g)
{
    const struct sph_case *c = g->c;
    if (c->periodic[0] != 1 && (left_wall(g) || right_wall(g)))
        return -1;
    if (c->periodic[2] != 1 && bottom(g))
        return -1;
    return 0;
}
