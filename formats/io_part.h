/* IPART, PART_nnnn, DETPART_nnnn and EPART: one line per particle,
 * "x z u w rho p m" in the legacy (7e16.8) layout, boundaries first. */
#ifndef SPH_IO_PART_H
#define SPH_IO_PART_H

#include <stddef.h>

#include "fields.h"

enum io_part_col { PART_X, PART_Z, PART_U, PART_W, PART_RHO, PART_P, PART_M, IO_PART_NCOL };

struct io_part_column {
    const char *key, *desc, *unit;
};
extern const struct io_part_column io_part_columns[IO_PART_NCOL];

/* A column given to the writer: exactly one of d and f is set. */
struct io_col {
    const double *d;
    const float *f;
};

/* Particle data as read: every column in double. A column flagged as float
 * in the reader's mask was rounded once from its decimal text to float,
 * exactly as a Fortran REAL(4) read does, and then stored in double. */
struct io_part {
    size_t n;
    double *col[IO_PART_NCOL];
};

/* Row k holds element slot[k] of each column (slot NULL: element k). */
void io_part_write(struct strbuf *sb, size_t n, const struct io_col cols[IO_PART_NCOL],
                   const int *slot);
/* Rows [k0, k1) only, for writing a large file in pieces. */
void io_part_write_rows(struct strbuf *sb, size_t k0, size_t k1,
                        const struct io_col cols[IO_PART_NCOL], const int *slot);
/* Reads particle rows. expect_n < 0 reads every line; otherwise exactly
 * expect_n rows must be present (extra lines are an error too).
 * f32_mask: bit c set = column c is REAL(4). */
enum sph_status io_part_read(const char *text, size_t len, const char *name, long expect_n,
                             unsigned f32_mask, struct io_part *p, struct sph_err *err);
void io_part_free(struct io_part *p);

#endif
