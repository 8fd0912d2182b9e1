/* The time loop (SOLVER_SPEC.md §2.1): step, advance the clock by the dt
 * the step chose, outputs on the legacy cadence, density filter after the
 * output, energy records, detailed output, EPART at the end. */
#ifndef SPH_SIMULATION_H
#define SPH_SIMULATION_H

#include "run.h"

enum sph_status simulation_run(struct sph_run *run, struct sph_err *err);

#endif
