/* The sliding wedge's measured motion (`Benchmark_4_run30.txt`, SOLVER_SPEC.md
 * §9.3): the number of records, then one record "time, x" per line with the
 * wedge's travel along the slope's horizontal in centimetres, list-directed.
 * The legacy reads exactly that many records and ignores the rest. */
#ifndef SPH_IO_WEDGE_MOTION_H
#define SPH_IO_WEDGE_MOTION_H

#include <stddef.h>

#include "sph_error.h"

struct sph_wedge_motion {
    size_t n;
    float *t, *x_cm;
};

/* Reads the count (at least 1) and that many records; values must be
 * finite and the times must not decrease (the wedge follows the interval
 * that holds the current time). Lines after the last record are ignored,
 * as the legacy does. */
enum sph_status io_wedge_motion_read(const char *text, size_t len, const char *name,
                                     struct sph_wedge_motion *m, struct sph_err *err);
void io_wedge_motion_free(struct sph_wedge_motion *m);

#endif
