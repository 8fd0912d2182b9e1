/* The option axes as data (options.c), made from formats/sph_axes.h: for
 * the checks and messages of load.c and the names report.c prints. */
#ifndef SPH_OPTIONS_TABLE_H
#define SPH_OPTIONS_TABLE_H

#include <stddef.h>

#include "io_indat.h"
#include "options.h"

enum sph_option_axis_id {
#define SPH_OPTION_ID(AXIS, field, indat, what, LIST) OPTION_AXIS_##AXIS,
    SPH_SOLVER_AXES(SPH_OPTION_ID)
#undef SPH_OPTION_ID
    SPH_OPTION_NAXES
};

struct sph_option_axis {
    const char *key;   /* INDAT field */
    const char *macro; /* in sph_options.h */
    const char *what;
    const struct sph_axis_member *members;
    size_t n;
    size_t indat_offset;  /* of the int in struct sph_indat */
    size_t option_offset; /* and in struct sph_options */
};

extern const struct sph_option_axis sph_option_axes[SPH_OPTION_NAXES];

/* the member with this value, or NULL */
const struct sph_axis_member *sph_option_member(enum sph_option_axis_id a, int value);
/* its words, "?" for an unknown value */
const char *sph_option_text(enum sph_option_axis_id a, int value);
/* "1 (Gaussian), 2 (quadratic) or 5 (Wendland)": the values this solver runs */
void sph_option_expected(enum sph_option_axis_id a, char *buf, size_t size);

#endif
