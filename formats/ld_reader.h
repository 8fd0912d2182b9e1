/* Fortran list-directed input (READ(unit,*)), as gfortran 12 reads it.
 *
 * One "read" is ld_begin(), then one getter per variable, then ld_end().
 * The rules (GENERATOR_SPEC.md §2): values are separated by blanks, tabs or
 * one comma; CR is a blank; a read that runs out of values on a line goes
 * on to the next non-blank line; "r*c" repeats c r times and "r*" gives r
 * null values; ",," is a null value and "/" ends the read: a variable that
 * gets a null value keeps what it had. ld_end() drops the rest of the line,
 * which is why Case files can carry a comment after their values.
 *
 * Every message names the source, the line and the field:
 *   "Case1.txt:14: iBC: expected an integer, got '3.0'". */
#ifndef SPH_LD_READER_H
#define SPH_LD_READER_H

#include <stddef.h>

#include "sph_error.h"

struct ld_reader {
    const char *name; /* source name used in messages */
    const char *text;
    size_t len;
    size_t pos;
    int line;      /* 1-based line of pos */
    int slash;     /* '/' seen in the current read */
    int rep_left;  /* pending repeats of rep_tok (or of a null) */
    const char *rep_tok;
    size_t rep_len;
    int rep_line;
    int item_line; /* line of the last item handed out */
    int read_line; /* line of the first item of the current read */
    int kept;      /* number of variables left unchanged in this read */
};

void ld_init(struct ld_reader *r, const char *name, const char *text, size_t len);
void ld_begin(struct ld_reader *r);
void ld_end(struct ld_reader *r);

/* Getters return SPH_OK (the variable was set or kept by a null value) or
 * SPH_EINPUT with a message. `field` names the variable; `what` (may be
 * NULL) refines "expected ..." for messages. */
enum sph_status ld_int(struct ld_reader *r, const char *field, int *v, struct sph_err *err);
enum sph_status ld_f32(struct ld_reader *r, const char *field, float *v, struct sph_err *err);
enum sph_status ld_f64(struct ld_reader *r, const char *field, double *v, struct sph_err *err);
/* CHARACTER(cap-1): quoted, or a token ended by a blank, comma, '/' or EOL */
enum sph_status ld_char(struct ld_reader *r, const char *field, char *v, size_t cap,
                        struct sph_err *err);

/* 1 when nothing but blank lines is left */
int ld_at_eof(struct ld_reader *r);

/* One-value reads: ld_begin, the getter, ld_end. */
enum sph_status ld_line_int(struct ld_reader *r, const char *field, int *v, struct sph_err *err);
enum sph_status ld_line_f32(struct ld_reader *r, const char *field, float *v, struct sph_err *err);
enum sph_status ld_line_f64(struct ld_reader *r, const char *field, double *v, struct sph_err *err);

#endif
