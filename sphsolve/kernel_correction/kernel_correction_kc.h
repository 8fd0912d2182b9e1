/* The KC kernel correction (i_kernelcorrection = 1; SOLVER_SPEC.md §4.9):
 * the legacy's KC changes neither W nor grad W; it normalises the XSPH
 * correction by the kernel's sum over the fluid,
 *   x' = u + eps sum_j m_j (u_j - u_i) W_ij / rhobar_ij / S_i,
 *   S_i = V_i W(0) + sum_j V_j W_ij  (j fluid; 1 where S_i < 0.1),
 * formed at every stage after the forces by a fluid-only sweep (the force
 * sweep's pairs, in its order), so the default and the legacy-exact builds
 * sum as the legacy does. */
#ifndef SPH_KERNEL_CORRECTION_KC_H
#define SPH_KERNEL_CORRECTION_KC_H

#include "../run.h"

/* sets p->kc_scale = 1 / S of every fluid particle (1 for the boundaries)
 * and turns the XSPH sums ux, wx into the corrections eps ux / S (the rates
 * then take them with run->par.xsph_eps = 1) */
void kernel_correction_kc(struct sph_run *run);

#endif
