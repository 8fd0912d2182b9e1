/* sph_options.h: the case's physics options as integer #defines, our
 * replacement for the generated SPHYSICS.mak and precision_kind.2D. */
#ifndef SPH_OPTIONS_HEADER_H
#define SPH_OPTIONS_HEADER_H

#include "case.h"
#include "strbuf.h"

void options_header_write(struct strbuf *sb, const struct sph_case *c);

#endif
