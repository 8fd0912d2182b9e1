/* The KGC kernel-gradient correction (i_kernelcorrection = 2; SOLVER_SPEC.md
 * §4.9): before every force sweep each particle's matrix
 *   M_i = -sum_j V_j grad_i W_ij (x) r_ij      (r_ij = r_i - r_j)
 * is summed over its boundary and fluid neighbours (the force sweep's pairs,
 * in its order), and the force sweep then uses L_i grad W on i's side of a
 * pair and L_j grad W on j's (pair_geom's two gradients), L = M^-1, which
 * makes the SPH gradient of a linear field exact. L is the identity for the
 * boundary particles, for particles out of the domain and where M is
 * ill-conditioned (|det M| <= 0.01 or a diagonal entry <= 0.25 in size,
 * after M is made symmetric), as in the legacy. W itself is unchanged. */
#ifndef SPH_KERNEL_CORRECTION_KGC_H
#define SPH_KERNEL_CORRECTION_KGC_H

#include "../run.h"

/* forms p->kgc_l11 .. l22 from the current positions and cell lists */
void kernel_correction_kgc(struct sph_run *run);

/* L_k g, the corrected gradient of particle k (its row of L times g) */
static inline void kgc_apply(const struct sph_particles *p, int k, sph_real gx, sph_real gz,
                             sph_real *cx, sph_real *cz)
{
    *cx = p->kgc_l11[k] * gx + p->kgc_l12[k] * gz;
    *cz = p->kgc_l21[k] * gx + p->kgc_l22[k] * gz;
}

#endif
