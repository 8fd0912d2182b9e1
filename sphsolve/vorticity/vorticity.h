/* Vorticity output (i_vort = 1; SOLVER_SPEC.md §4.10, §8.5): the
 * y-vorticity du/dz - dw/dx of each fluid particle from its fluid
 * neighbours,
 *   curl_a_i = sum_j (w_i - w_j) dW/dx m_j/rho_i,
 *   curl_b_i = sum_j (u_i - u_j) dW/dz m_j/rho_i,   omega_i = curl_a_i - curl_b_i
 * (j the same with m_i/rho_j and grad W unchanged, as the legacy keeps it).
 * Summed at each stage of an output step, after the forces (the last
 * stage's stays, as the legacy's ac leaves it), by a fluid-only sweep of
 * its own: a run without it, and the steps between outputs, pay nothing. */
#ifndef SPH_VORTICITY_H
#define SPH_VORTICITY_H

#include "../run.h"

void vorticity_sweep(struct sph_run *run);

#endif
