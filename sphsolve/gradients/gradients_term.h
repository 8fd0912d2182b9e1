/* The CSPH velocity gradients (SOLVER_SPEC.md §4.10), a side product of
 * the pair sweep that the sub-particle-scale model reads:
 *   du/dx|_i ~ sum_j V_j (u_j - u_i) dW_ij/dx_i
 * The terms are the pair's v_ij V_other grad W; both particles subtract
 * theirs (grad W is not negated for j, as the legacy keeps it). */
#ifndef SPH_GRADIENTS_TERM_H
#define SPH_GRADIENTS_TERM_H

#include "../pair/pair_terms.h"

SPH_PAIR_FN void gradients_term(const struct pair_geom *g, struct pair_io *c)
{
    const sph_real dux = PAIR_IN(c, DUX), duz = PAIR_IN(c, DUZ);
    const sph_real xj = PAIR_IN(c, VJ) * g->frx, zj = PAIR_IN(c, VJ) * g->frz;
    PAIR_PUT_I(c, DUDX, dux * xj);
    PAIR_PUT_I(c, DUDZ, dux * zj);
    PAIR_PUT_I(c, DWDX, duz * xj);
    PAIR_PUT_I(c, DWDZ, duz * zj);
    const sph_real xi = PAIR_IN(c, VI) * g->frxj, zi = PAIR_IN(c, VI) * g->frzj;
    PAIR_PUT_J(c, DUDX, dux * xi);
    PAIR_PUT_J(c, DUDZ, dux * zi);
    PAIR_PUT_J(c, DWDX, duz * xi);
    PAIR_PUT_J(c, DWDZ, duz * zi);
}

#endif
