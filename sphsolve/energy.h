/* ENERGY records: kinetic, potential and thermal energy of the fluid and
 * of the boundary particles, summed in index order (SOLVER_SPEC.md §8.3). */
#ifndef SPH_ENERGY_H
#define SPH_ENERGY_H

#include "io_energy.h"
#include "run.h"

void energy_compute(const struct sph_run *run, struct sph_energy_row *row);

#endif
