/* Value checks of the case model, shared by the Case-file reader
 * (case_legacy.c) and the YAML reader (case_yaml.c), so that both refuse
 * the same values with the same words.
 *
 * A check returns NULL when the value is acceptable, else what was expected
 * ("1 (repulsive) or 2 (dynamic)"); each reader wraps that in its own
 * "where: field: expected <what>, got '<text>'", naming the field and the
 * position its syntax has. Texts that carry numbers are written into a
 * struct case_text the caller provides. A warning function returns NULL or
 * the text of a warning about a value the legacy generator accepted but that
 * selects no solver variant (the value is kept, so the files stay the
 * legacy's). */
#ifndef SPH_CASE_CHECK_H
#define SPH_CASE_CHECK_H

#include "case.h"

struct case_text {
    char s[256];
};

/* Printed after "got '...'" when the box spacing check fails. */
#define CASE_SPACING_TAIL ": the box is too small for one particle"

const char *case_check_finite(double v);
const char *case_check_positive(double v);
const char *case_check_antifer_top(float bottom, float top);

/* options */
const char *case_check_restart(int v);
const char *case_check_steps(int v); /* Verlet and density-filter periods */
const char *case_check_eos(int v);
const char *case_check_h_swl(int eos, double v);
const char *case_check_boundary(int v);
/* The legacy reads a dynamic-boundary period of 0 as 1 (no correction). */
int case_dbc_period(int v);
const char *case_check_dbc_period(int integrator, int v);
const char *case_check_geometry(int v);
const char *case_check_riemann(int viscosity, int v);
const char *case_check_precision(int v);

/* domain: the axis (0 x, 1 y, 2 z) whose flag is refused, or -1 */
int case_check_periodic(int geometry, const int periodic[3], const char **what);
/* Box spacing along x (axis 0, against LX), z (axis 1, against LZ) or, in
 * 3D, y (axis 2, against LY): at least two spacings across the box. Other
 * geometries pass. */
const char *case_check_box_spacing(const struct sph_case *c, int axis, struct case_text *t);

/* domain.boundary_layers (YAML only): NULL when the case can have them */
const char *case_check_boundary_layers(const struct sph_case *c);

/* objects */
const char *case_check_obstacle_shape(int v);
const char *case_check_obstacle_kind(int boundary, int kind);
const char *case_check_ndens(int v);
const char *case_check_paddle_type(int v);
const char *case_check_body_type(int v);
const char *case_check_wedge(int wavemaker_answer);

/* fluid */
const char *case_check_initial(int v);
const char *case_check_count(int v);
/* A fill region's range along x (axis 0), z (axis 1) or y (axis 2, 3D)
 * must overlap the box; other geometries pass. */
const char *case_check_fill(const struct sph_case *c, int axis, double lo, double hi,
                            struct case_text *t);

/* warnings and notes */
const char *case_warn_kernel(int v, struct case_text *t);
const char *case_warn_integrator(int v, struct case_text *t);
const char *case_warn_filter(int v, struct case_text *t);
const char *case_warn_kernel_correction(int v, struct case_text *t);
const char *case_warn_viscosity(int v, struct case_text *t);
const char *case_warn_eos(int eos);
const char *case_warn_beach_slope(float deg);
const char *case_warn_lattice(int v, struct case_text *t);
/* axis as in case_check_fill */
const char *case_warn_fill(int axis, double lo, double hi, struct case_text *t);
const char *case_note_riemann(int riemann, int density_filter);

#endif
