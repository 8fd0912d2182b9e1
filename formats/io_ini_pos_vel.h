/* INI_POS_VEL, the particles of an external (geometry 3) case
 * (GENERATOR_SPEC.md §3.4): "np, nb, nbf", "dx, dz", "lattice", then one
 * record "x, z, u, w" per particle, boundaries (fixed ones first) before
 * fluid. List-directed, as the legacy reads it. */
#ifndef SPH_IO_INI_POS_VEL_H
#define SPH_IO_INI_POS_VEL_H

#include <stddef.h>

#include "sph_error.h"

struct sph_ini_pos_vel {
    int np, nb, nbf, lattice;
    double dx, dz;
    double *x, *z;
    float *u, *w;
};

/* Reads and checks the file: counts with 0 <= nbf <= nb <= np, np >= 1;
 * positive spacings; np finite particle records. The arrays grow with the
 * records read, so a count the file does not hold is refused at its end
 * instead of being allocated. */
enum sph_status io_ini_pos_vel_read(const char *text, size_t len, const char *name,
                                    struct sph_ini_pos_vel *e, struct sph_err *err);
void io_ini_pos_vel_free(struct sph_ini_pos_vel *e);

#endif
