/* Refusing runs that cannot fit, before they allocate or start (exit 2,
 * the numbers in the message): the particle arrays and the cell grid
 * against the memory available (formats/sph_resources.h), the outputs the
 * run will write against the free disk space. */
#ifndef SPH_CAPACITY_H
#define SPH_CAPACITY_H

#include "run.h"

/* From INDAT alone (np, the domain vlx x vlz, h), before any allocation;
 * path, np_line and h_line name INDAT and its lines in the messages. */
enum sph_status capacity_check_memory(const struct sph_run *run, const struct sph_indat *d,
                                      const char *path, int np_line, int h_line,
                                      struct sph_err *err);
/* Before the time loop: the PART outputs (legacy and HDF5) from the
 * current time to tmax, and the resume snapshots. */
enum sph_status capacity_check_disk(const struct sph_run *run, struct sph_err *err);

#endif
