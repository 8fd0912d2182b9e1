/* The pair sweep over the cell grid, in the legacy order (SOLVER_SPEC.md
 * §4.2): first from cells with boundary particles, then from cells with
 * fluid particles; for each origin cell its East, North, North-West and
 * North-East neighbours, then every cell with itself. It visits every
 * boundary-fluid and fluid-fluid pair closer than 2h exactly once, always
 * with i in the origin cell, and never a boundary-boundary pair.
 *
 * The summation order of every accumulator follows from this order, which
 * is why it is kept. Include this file after defining
 *   SWEEP_NAME   the function to define: void SWEEP_NAME(struct sph_run *, void *)
 *   SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2)   the pair body (0-based i, j)
 * It is included once per pair body (force sweep per kernel, filters). */

#include "run.h"

static void SWEEP_NAME(struct sph_run *run, void *ctx)
{
    const struct sph_cells *c = &run->cells;
    const sph_pos *x = run->p.x, *z = run->p.z;
    const sph_real fourh2 = run->par.fourh2;
    const int ncx = c->ncx, ncz = c->ncz, nct = c->nct;
    (void)ctx;

/* all pairs between the kind-k1 list of cell a and the kind-k2 list of cell b */
#define SWEEP_CELLS(a, b, k1, k2)                                                                 \
    do {                                                                                          \
        const int *la_ = c->list[k1] + c->start[k1][a], *lb_ = c->list[k2] + c->start[k2][b];     \
        const int na_ = c->start[k1][(a) + 1] - c->start[k1][a];                                  \
        const int nb_ = c->start[k2][(b) + 1] - c->start[k2][b];                                  \
        for (int ii_ = 0; ii_ < na_; ii_++) {                                                     \
            const int i = la_[ii_];                                                               \
            for (int jj_ = 0; jj_ < nb_; jj_++) {                                                 \
                const int j = lb_[jj_];                                                           \
                const sph_pos drx = x[i] - x[j], drz = z[i] - z[j];                               \
                const sph_real rr2 = (sph_real)(drx * drx + drz * drz);                           \
                if (rr2 < fourh2 && rr2 > R(1.e-18))                                              \
                    SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2);                                    \
            }                                                                                     \
        }                                                                                         \
    } while (0)

/* origin cell a against neighbour b: the other kinds, boundary lists first */
#define SWEEP_NEIGHBOUR(a, b, k1)                                                                 \
    do {                                                                                          \
        for (int k2_ = (k1) == KIND_BOUNDARY ? KIND_FLUID : KIND_BOUNDARY; k2_ <= KIND_FLUID;     \
             k2_++)                                                                               \
            if (c->start[k2_][(b) + 1] != c->start[k2_][b])                                       \
                SWEEP_CELLS(a, b, k1, k2_);                                                       \
    } while (0)

    for (int k1 = KIND_BOUNDARY; k1 <= KIND_FLUID; k1++) {
        const int *st = c->start[k1];
        for (int lz = 0; lz < ncz; lz++) {
            for (int lx = 0; lx < ncx; lx++) {
                const int j1 = lx + lz * ncx;
                if (st[j1 + 1] == st[j1])
                    continue;
                if (lx + 1 < ncx)
                    SWEEP_NEIGHBOUR(j1, j1 + 1, k1); /* East */
                if (lz + 1 < ncz) {
                    SWEEP_NEIGHBOUR(j1, j1 + ncx, k1); /* North */
                    if (lx > 0)
                        SWEEP_NEIGHBOUR(j1, j1 + ncx - 1, k1); /* North-West */
                    if (lx + 1 < ncx)
                        SWEEP_NEIGHBOUR(j1, j1 + ncx + 1, k1); /* North-East */
                }
            }
        }
        /* each cell with itself: boundary-fluid from the boundary pass,
         * fluid-fluid once (j after i in the list) */
        for (int j1 = 0; j1 < nct; j1++) {
            const int na = st[j1 + 1] - st[j1];
            if (na == 0)
                continue;
            const int *la = c->list[k1] + st[j1];
            if (k1 == KIND_BOUNDARY) {
                SWEEP_CELLS(j1, j1, KIND_BOUNDARY, KIND_FLUID);
            } else {
                for (int ii = 0; ii < na; ii++) {
                    const int i = la[ii];
                    for (int jj = ii + 1; jj < na; jj++) {
                        const int j = la[jj];
                        const sph_pos drx = x[i] - x[j], drz = z[i] - z[j];
                        const sph_real rr2 = (sph_real)(drx * drx + drz * drz);
                        if (rr2 < fourh2 && rr2 > R(1.e-18))
                            SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2);
                    }
                }
            }
        }
    }
#undef SWEEP_CELLS
#undef SWEEP_NEIGHBOUR
}
