/* Field tables: one description per value of a legacy file, shared by the
 * text writers and readers (and later HDF5 attributes and YAML keys). */
#ifndef SPH_FIELDS_H
#define SPH_FIELDS_H

#include <stddef.h>

#include "ld_reader.h"
#include "strbuf.h"

enum io_type { IO_INT, IO_F32, IO_F64 };

enum io_fmt {
    IO_LI,     /* list-directed integer */
    IO_LR4,    /* list-directed REAL(4) */
    IO_LR8,    /* list-directed REAL(8) */
    IO_ES13_7, /* ES13.7 */
    IO_E16_8,  /* E16.8 */
};

struct io_field {
    const char *key;  /* legacy variable name */
    const char *desc; /* one line for people */
    const char *unit; /* SI unit, "" when dimensionless or a code */
    enum io_type type;
    enum io_fmt fmt;
    size_t offset; /* in the record struct */
};

/* Appends the value of f in record (without newline). */
void io_put_value(struct strbuf *sb, const struct io_field *f, const void *record);
/* Writes each field on its own line. */
void io_put_lines(struct strbuf *sb, const struct io_field *fields, size_t n, const void *record);
/* Reads one value into record->f (the caller frames the read). */
enum sph_status io_get_value(struct ld_reader *r, const struct io_field *f, void *record,
                             struct sph_err *err);
/* Reads each field from its own record (line), like Fortran `read(u,*) v`.
 * lines (may be NULL) receives the line each field was read from. */
enum sph_status io_get_lines(struct ld_reader *r, const struct io_field *fields, size_t n,
                             void *record, int *lines, struct sph_err *err);
/* A whole file of one value per line (INDAT, matlabin): record is zeroed
 * first; `name` is used in messages. */
enum sph_status io_read_line_file(const char *text, size_t len, const char *name,
                                  const struct io_field *fields, size_t n, void *record,
                                  size_t record_size, int *lines, struct sph_err *err);
/* Reads records of n fields each (one record per line, as written by
 * io_put_row) until the end of the text; *rows is malloc'ed, row_size
 * bytes per row. */
enum sph_status io_get_rows(struct ld_reader *r, const struct io_field *fields, size_t n,
                            size_t row_size, void **rows, size_t *nrows, struct sph_err *err);
/* Writes the n fields of one record on one line. */
void io_put_row(struct strbuf *sb, const struct io_field *fields, size_t n, const void *record);
/* Value as double (for printing and comparisons). */
double io_value(const struct io_field *f, const void *record);

#endif
