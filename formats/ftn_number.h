/* Fortran-compatible number printing and parsing, in one place.
 *
 * Printing reproduces gfortran 12 byte for byte (GENERATOR_SPEC.md §6.2,
 * SOLVER_SPEC.md §8.1): list-directed INTEGER / REAL(4) / REAL(8) /
 * CHARACTER, and the edit descriptors Ew.d, ESw.d and Iw. Decimal rounding
 * is round-half-even on the exact binary value, which is what glibc printf
 * does. A float argument is printed from its exact value (promoted to
 * double).
 *
 * Parsing accepts what Fortran list-directed and E-format input accept:
 * "3.0000000E-02", "280285.719", ".5", "1.", "1.0d-6", "1.0q2", "1.0+3",
 * "Infinity", "NaN"; integers with an optional sign. REAL(4) values are
 * rounded once, directly from the decimal text (strtof), as gfortran does. */
#ifndef SPH_FTN_NUMBER_H
#define SPH_FTN_NUMBER_H

#include <stddef.h>

#include "strbuf.h"

/* list-directed output items; each starts with its own blank */
void ftn_li(struct strbuf *sb, long v);    /* INTEGER: 12 characters */
void ftn_lr4(struct strbuf *sb, float v);  /* REAL(4): 17 characters */
void ftn_lr8(struct strbuf *sb, double v); /* REAL(8): 26 characters */
/* CHARACTER(len): a blank, then s padded with blanks (or cut) to len */
void ftn_lc(struct strbuf *sb, const char *s, int len);

/* one list-directed item on a line of its own */
void ftn_li_line(struct strbuf *sb, long v);
void ftn_lr4_line(struct strbuf *sb, float v);
void ftn_lr8_line(struct strbuf *sb, double v);

/* edit descriptors */
void ftn_e(struct strbuf *sb, double v, int w, int d);  /* Ew.d */
void ftn_es(struct strbuf *sb, double v, int w, int d); /* ESw.d */
void ftn_i(struct strbuf *sb, long v, int w);           /* Iw */

/* Parsing of one token (not NUL-terminated). Return 0 on success, -1 when
 * the text is not a number of that kind (or is out of range for int). */
int ftn_parse_int(const char *s, size_t n, int *out);
int ftn_parse_f32(const char *s, size_t n, float *out);
int ftn_parse_f64(const char *s, size_t n, double *out);

#endif
