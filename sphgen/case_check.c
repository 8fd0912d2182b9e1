#include "case_check.h"

#include <math.h>
#include <stdio.h>

/* Reals must be finite everywhere; positive where a size is asked for. */
const char *case_check_finite(double v) { return isfinite(v) ? NULL : "a finite number"; }

const char *case_check_positive(double v)
{
    return isfinite(v) && v > 0 ? NULL : "a number > 0";
}

const char *case_warn_beach_slope(float deg)
{
    return deg > 0 ? NULL
                   : "a beach slope of 0 degrees or less makes no sloping bed (the legacy "
                     "generates none): only the flat part has a bed";
}

const char *case_check_antifer_top(float bottom, float top)
{
    /* top = 0 is a triangle; a top wider than the bottom turns the flanks
     * inside out */
    return isfinite(top) && top >= 0 && top <= bottom ? NULL : "a width from 0 to the bottom width";
}

const char *case_check_restart(int v)
{
    return v >= 0 && v <= 3 ? NULL
                            : "0 (new), 1 (restart), 2 (new with checkpoints) or 3 (restart with "
                              "checkpoints)";
}

const char *case_check_steps(int v) { return v >= 1 ? NULL : "a number of steps >= 1"; }

const char *case_check_eos(int v)
{
    return v >= 1 && v <= 3 ? NULL : "1 (Tait), 2 (ideal gas) or 3 (Morris)";
}

const char *case_check_h_swl(int eos, double v)
{
    if (!isfinite(v))
        return "a finite number";
    /* the Tait and Morris sound speeds take its square root */
    if ((eos == 1 || eos == 3) && !(v > 0))
        return "a depth > 0";
    return NULL;
}

const char *case_check_boundary(int v)
{
    return v == 1 || v == 2 ? NULL : "1 (repulsive) or 2 (dynamic)";
}

int case_dbc_period(int v) { return v == 0 ? 1 : v; }

const char *case_check_dbc_period(int integrator, int v)
{
    if (v < 0)
        return "a number of steps >= 1 (1 = no correction)";
    if (integrator == 2 && v != 1)
        return "1: the correction does not work with the Verlet algorithm";
    return NULL;
}

const char *case_check_geometry(int v)
{
    return v >= 1 && v <= 3 ? NULL : "1 (box), 2 (beach) or 3 (external geometry file)";
}

const char *case_check_riemann(int viscosity, int v)
{
    if (v < 0 || v > 2)
        return "0 (none), 1 (conservative) or 2 (non-conservative)";
    if (v > 0 && viscosity == 1)
        return "0: a Riemann solver cannot be combined with artificial viscosity";
    return NULL;
}

const char *case_check_precision(int v)
{
    return v == 1 || v == 2 ? NULL : "1 (single) or 2 (double)";
}

int case_check_periodic(int geometry, const int periodic[3], const char **what)
{
    if (geometry == GEOM_BEACH && (periodic[0] == 1 || periodic[2] == 1)) {
        *what = "0: a beach cannot be periodic in x or z";
        return periodic[0] == 1 ? 0 : 2;
    }
    for (int k = 0; k < 3; k++)
        if (periodic[k] != 0 && periodic[k] != 1) {
            *what = "0 or 1";
            return k;
        }
    *what = NULL;
    return -1;
}

const char *case_check_boundary_layers(const struct sph_case *c)
{
    if (c->boundary_layers < 2 || c->boundary_layers > 6)
        return "2 (the legacy's two staggered layers) to 6";
    if (c->boundary_layers == 2)
        return NULL;
    if (c->boundary != 2)
        return "2: more layers need dynamic boundaries (options.boundary: dynamic)";
    if (c->dim != 2)
        return "2: more layers are not implemented yet in 3D";
    if (c->geometry != GEOM_BOX || c->slope_deg != 0.0f)
        return "2: more layers are implemented for a box with a flat floor only";
    if (c->periodic[0] == 1 || c->periodic[2] == 1)
        return "2: more layers are not implemented yet with periodicity in x or z";
    return NULL;
}

const char *case_check_box_spacing(const struct sph_case *c, int axis, struct case_text *t)
{
    if (c->geometry != GEOM_BOX)
        return NULL;
    double l = axis == 0 ? c->lx : axis == 2 ? c->ly : c->lz;
    double d = axis == 0 ? c->dx : axis == 2 ? c->dy : c->dz;
    /* at least one particle spacing inside the walls */
    if (lround(l / d) >= 2)
        return NULL;
    snprintf(t->s, sizeof t->s, "at most half the box %s %.9g",
             axis == 0 ? "length" : axis == 2 ? "width" : "height", l);
    return t->s;
}

const char *case_check_obstacle_shape(int v)
{
    return v == OBST_RECT || v == OBST_TRAPEZOID ? NULL : "1 (rectangular) or 2 (trapezoid)";
}

const char *case_check_obstacle_kind(int boundary, int kind)
{
    if (boundary == 1 && kind == 1)
        return "2 (hollow): solid obstacles need dynamic boundaries";
    return kind == 1 || kind == 2 ? NULL : "1 (solid) or 2 (hollow)";
}

const char *case_check_ndens(int v) { return v >= 1 ? NULL : "an integer >= 1"; }

const char *case_check_paddle_type(int v)
{
    return v >= 1 && v <= 3 ? NULL : "1 (piston), 2 (piston-flap) or 3 (prescribed motion)";
}

const char *case_check_body_type(int v)
{
    if (v == 4)
        return "1 (square) or 2 (antifer): type 4 is the legacy's 'write your own'";
    return v == BODY_SQUARE || v == BODY_ANTIFER ? NULL : "1 (square) or 2 (antifer)";
}

const char *case_check_wedge(int wavemaker_answer)
{
    return wavemaker_answer == 1 ? "0: a wedge cannot be combined with a wavemaker" : NULL;
}

const char *case_check_initial(int v)
{
    return v >= INIT_SET && v <= INIT_DROP ? NULL : "1 (set), 2 (fill) or 3 (drop)";
}

const char *case_check_count(int v) { return v >= 0 ? NULL : "a count >= 0"; }

const char *case_check_fill(const struct sph_case *c, int axis, double lo, double hi,
                            struct case_text *t)
{
    double l = axis == 0 ? c->lx : axis == 2 ? c->ly : c->lz;
    if (c->geometry != GEOM_BOX || !(hi < 0 || lo > l))
        return NULL;
    snprintf(t->s, sizeof t->s, "a range that overlaps the box [0, %.9g]", l);
    return t->s;
}

const char *case_warn_kernel(int v, struct case_text *t)
{
    if (v == 1 || v == 2 || v == 3 || v == 5)
        return NULL;
    snprintf(t->s, sizeof t->s, "kernel %d is not 1, 2, 3 or 5: no solver kernel matches it", v);
    return t->s;
}

const char *case_warn_integrator(int v, struct case_text *t)
{
    if (v >= 1 && v <= 4)
        return NULL;
    snprintf(t->s, sizeof t->s,
             "time stepping %d is not 1-4: the legacy makefile treats it as Beeman", v);
    return t->s;
}

const char *case_warn_filter(int v, struct case_text *t)
{
    if (v >= 0 && v <= 2)
        return NULL;
    snprintf(t->s, sizeof t->s, "density filter %d is not 0, 1 or 2: no filter will be used", v);
    return t->s;
}

const char *case_warn_kernel_correction(int v, struct case_text *t)
{
    if (v >= 0 && v <= 2)
        return NULL;
    snprintf(t->s, sizeof t->s,
             "kernel correction %d is not 0, 1 or 2: no solver variant matches it", v);
    return t->s;
}

const char *case_warn_viscosity(int v, struct case_text *t)
{
    if (v >= 1 && v <= 3)
        return NULL;
    snprintf(t->s, sizeof t->s,
             "viscosity %d is not 1, 2 or 3: the legacy makefile selects laminar + SPS", v);
    return t->s;
}

const char *case_warn_eos(int eos)
{
    if (eos != 2)
        return NULL;
    return "with the ideal-gas equation of state the legacy generator leaves B = 0, so the "
           "fluid gets infinite density (IPART holds Infinity and NaN); the file is written as "
           "the legacy wrote it";
}

const char *case_warn_lattice(int v, struct case_text *t)
{
    if (v == 1 || v == 2)
        return NULL;
    snprintf(t->s, sizeof t->s,
             "lattice %d is neither 1 (SC) nor 2 (BCC): the legacy places SC points with half "
             "the mass",
             v);
    return t->s;
}

const char *case_warn_fill(int axis, double lo, double hi, struct case_text *t)
{
    if (!(lo > hi))
        return NULL;
    if (axis == 0 || axis == 2)
        snprintf(t->s, sizeof t->s,
                 "fill %cMin %.9g is beyond %cMax %.9g: the region adds no particles",
                 axis == 0 ? 'X' : 'Y', lo, axis == 0 ? 'X' : 'Y', hi);
    else
        snprintf(t->s, sizeof t->s,
                 "fill ZMin %.9g is above ZMax %.9g (rows start at the floor whatever ZMin "
                 "says, up to ZMax)",
                 lo, hi);
    return t->s;
}

const char *case_note_riemann(int riemann, int density_filter)
{
    return riemann > 0 && density_filter > 0
               ? "a Riemann solver is used, so the density filter is switched off"
               : NULL;
}
