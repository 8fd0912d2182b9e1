/* Reader of legacy SPHYSICSgen_2D Case files (CaseN.txt): the same records,
 * in the same order, with the same conditional questions
 * (GENERATOR_SPEC.md §3), read with Fortran list-directed rules. Values the
 * legacy generator stopped on are refused here with file:line messages;
 * values it accepted but that select no solver variant are accepted with a
 * warning, so that existing Case files keep generating the same files. */
#ifndef SPH_CASE_LEGACY_H
#define SPH_CASE_LEGACY_H

#include <stdio.h>

#include "case.h"
#include "sph_error.h"

/* Parses text (name is used in messages) into c. Notes (informational) and
 * warnings (values kept for compatibility that deserve a look) go to the
 * two streams, either may be NULL, one per line: "name:line: note: ...". */
enum sph_status case_read_legacy(const char *text, size_t len, const char *name,
                                 struct sph_case *c, FILE *notes, FILE *warnings,
                                 struct sph_err *err);

#endif
