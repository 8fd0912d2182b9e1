/* DT: a header line " time dt1 dt2 dt_new", then one list-directed line of
 * four REAL(4) per PART output (SOLVER_SPEC.md §3.3). */
#ifndef SPH_IO_DT_H
#define SPH_IO_DT_H

#include "fields.h"

struct sph_dt_row {
    float time, dt1, dt2, dt_new;
};

#define IO_DT_NFIELDS 4
extern const struct io_field io_dt_fields[IO_DT_NFIELDS];

void io_dt_header(struct strbuf *sb);
void io_dt_row(struct strbuf *sb, const struct sph_dt_row *row);
/* Reads the whole file; *rows is malloc'ed (free it). */
enum sph_status io_dt_read(const char *text, size_t len, const char *name,
                           struct sph_dt_row **rows, size_t *n, struct sph_err *err);

#endif
