/* The sub-particle-scale stresses of the fluid particles, from the
 * velocity gradients the sweep just accumulated (SOLVER_SPEC.md §4.5): an
 * eddy viscosity nu_t = (C_s dp)^2 |S|, with |S|^2 = 2 S_ij S_ij, and
 *   tau_ij = 2 nu_t S_ij - 2/3 nu_t div u delta_ij - 2/3 C_I dp^2 |S|^2 delta_ij
 * stored as tau/rho for the next sweep (boundary particles keep 0). */
#ifndef SPH_SPS_STRESS_H
#define SPH_SPS_STRESS_H

#include "../run.h"

void sps_stresses(struct sph_run *run);
/* the same for fluid particles [lo, hi) (inside a parallel region: the
 * particles a thread has just summed) */
void sps_stresses_range(struct sph_run *run, size_t lo, size_t hi);

#endif
