/* NORMALS.init (repulsive boundaries): one 96-character line per boundary
 * particle, 2(e16.8,' '),4(i6,' '),4(e16.8,' '): the unit normal, the
 * particle index, 0, the indices of its two neighbours along the wall, and
 * the particle position. The solver reads it list-directed. */
#ifndef SPH_IO_NORMALS_H
#define SPH_IO_NORMALS_H

#include <stddef.h>

#include "fields.h"

struct sph_normal {
    float xn, zn;  /* unit normal */
    int index;     /* 1-based particle index */
    int rank;      /* always 0 (an MPI leftover) */
    int prev, next; /* 1-based neighbour indices */
    float x, z;    /* position */
};

void io_normals_write(struct strbuf *sb, const struct sph_normal *rows, size_t n);
/* Reads exactly n rows (n < 0: all). *rows is malloc'ed. */
enum sph_status io_normals_read(const char *text, size_t len, const char *name, long expect_n,
                                struct sph_normal **rows, size_t *n, struct sph_err *err);

#endif
