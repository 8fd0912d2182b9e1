/* The candidate search of the dynamic-boundary force sweep on AVX-512
 * builds: while it tests eight candidates at a time (as pair_search.h
 * does), it also forms the accepted pairs' inputs (the values
 * pair_dynamic_gather forms, with the same operations) from the particle
 * fields the sweep keeps in list order (sph_cells.view), and compresses
 * them into the batch. The candidates' fields are then read as
 * consecutive memory once, instead of pair by pair. */
#ifndef SPH_PAIR_DYNAMIC_SEARCH_H
#define SPH_PAIR_DYNAMIC_SEARCH_H

#include "../pair_search.h"
#include "pair_dynamic.h"

#if SPH_SEARCH_AVX512 && !SPH_LEGACY_EXACT
#define SPH_PAIR_DYNAMIC_SEARCH 1

/* Appends the pairs of i with entries [j0, j1) of the kind-k2 lists, with
 * their separations and inputs, to b (room for j1 - j0 + SPH_SEARCH_SLACK
 * entries); returns their number. */
static inline int pair_dynamic_search(const struct sph_run *run, int k2, int j0, int j1, int i,
                                      sph_pos xi, sph_pos zi, int tensile, struct pair_batch *b)
{
    const struct sph_cells *c = &run->cells;
    const struct sph_particles *p = &run->p;
    const sph_pos *cx = c->cx[k2], *cz = c->cz[k2];
    const int *list = c->list[k2];
    sph_real *const *v = c->view[k2];
    const __m512d vxi = _mm512_set1_pd(xi), vzi = _mm512_set1_pd(zi);
    const __m512d vlim = _mm512_set1_pd(run->par.fourh2), vmin = _mm512_set1_pd(1.e-18);
    const __m512d ui = _mm512_set1_pd(p->u[i]), wi = _mm512_set1_pd(p->w[i]);
    const __m512d rhoi = _mm512_set1_pd(p->rho[i]), csi = _mm512_set1_pd(p->cs[i]);
    const __m512d pri = _mm512_set1_pd(p->pr[i]), mi = _mm512_set1_pd(p->m[i]);
    const __m512d tri = _mm512_set1_pd(tensile ? tensile_r(p, i) : 0);
    const __m256i vi = _mm256_set1_epi32(i);
    /* locals: the vector stores may alias anything, so the compiler
     * would reload pointers read through memory on every iteration */
    const sph_real *vu = v[VIEW_U], *vw = v[VIEW_W], *vrho = v[VIEW_RHO], *vcs = v[VIEW_CS];
    const sph_real *vpr = v[VIEW_PR], *vm = v[VIEW_M], *vtr = tensile ? v[VIEW_TR] : NULL;
    int *bj = b->j, *bi = b->i;
    sph_pos *bdx = b->drx, *bdz = b->drz;
    sph_real *in_dux = b->in[IN_DUX], *in_duz = b->in[IN_DUZ], *in_rho = b->in[IN_RHO_SUM];
    sph_real *in_cs = b->in[IN_CS_SUM], *in_pr = b->in[IN_PR_SUM], *in_tr = b->in[IN_TENSILE];
    sph_real *in_mi = b->in[IN_MI], *in_mj = b->in[IN_MJ];
    const int n0 = b->n;
    int n = n0;
/* the accepted lanes of x, stored from entry n of dst */
#define PUT(dst, x) _mm512_storeu_pd((dst) + n, _mm512_maskz_compress_pd(m, x))
#define FIELD(f) _mm512_maskz_loadu_pd(valid, (f) + jj)
    for (int jj = j0; jj < j1; jj += 8) {
        const int left = j1 - jj;
        const __mmask8 valid = left >= 8 ? (__mmask8)0xff : (__mmask8)((1u << left) - 1);
        const __m512d dx = _mm512_sub_pd(vxi, _mm512_maskz_loadu_pd(valid, cx + jj));
        const __m512d dz = _mm512_sub_pd(vzi, _mm512_maskz_loadu_pd(valid, cz + jj));
        const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dz, dz));
        __mmask8 m = _mm512_mask_cmp_pd_mask(valid, r2, vlim, _CMP_LT_OQ);
        m = _mm512_mask_cmp_pd_mask(m, r2, vmin, _CMP_GT_OQ);
        if (!m)
            continue;
        const __m256i vj = _mm256_maskz_compress_epi32(m, _mm256_maskz_loadu_epi32(valid, list + jj));
        _mm256_storeu_si256((__m256i *)(bj + n), vj);
        _mm256_storeu_si256((__m256i *)(bi + n), vi);
        PUT(bdx, dx);
        PUT(bdz, dz);
        PUT(in_dux, _mm512_sub_pd(ui, FIELD(vu)));
        PUT(in_duz, _mm512_sub_pd(wi, FIELD(vw)));
        PUT(in_rho, _mm512_add_pd(rhoi, FIELD(vrho)));
        PUT(in_cs, _mm512_add_pd(csi, FIELD(vcs)));
        PUT(in_pr, _mm512_add_pd(pri, FIELD(vpr)));
        if (tensile)
            PUT(in_tr, _mm512_add_pd(tri, FIELD(vtr)));
        _mm512_storeu_pd(in_mi + n, mi);
        PUT(in_mj, FIELD(vm));
        n += __builtin_popcount(m);
    }
#undef PUT
#undef FIELD
    return n - n0;
}
#else
#define SPH_PAIR_DYNAMIC_SEARCH 0
#endif

#endif
