/* The force sweep ("ac"): accelerations, density and energy rates and the
 * XSPH correction of every integrated particle, then gravity and XSPH
 * velocities ("correct"). */
#ifndef SPH_INTERACTION_H
#define SPH_INTERACTION_H

#include "run.h"

void interaction_forces(struct sph_run *run);
/* adds gravity to the fluid and sets xdot = u + xcor */
void interaction_correct(struct sph_run *run);

#endif
