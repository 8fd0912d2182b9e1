#ifndef SPH_PARTICLES_H
#define SPH_PARTICLES_H

#include "run.h"

/* Allocates every particle array for n particles, zeroed. */
enum sph_status particles_alloc(struct sph_particles *p, size_t n, struct sph_err *err);
void particles_free(struct sph_particles *p);

#endif
