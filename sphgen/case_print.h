/* Prints the case model as "key = value" lines (sphgen --dump). */
#ifndef SPH_CASE_PRINT_H
#define SPH_CASE_PRINT_H

#include <stdio.h>

#include "case.h"

void case_print(FILE *fp, const struct sph_case *c);

#endif
