/* Writer of YAML case files (sphgen --to-yaml). It writes every key that
 * applies to the case, in the order the reader takes them, with a short
 * comment; numbers are the shortest decimal that reads back to the same
 * float or double, so the files generated from the YAML are the Case
 * file's byte for byte. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "case_physics.h"
#include "case_yaml.h"

/* Comments start in this column, when the line leaves room. */
#define COMMENT_COL 36

struct num {
    char s[40];
};

/* "4" would read as an integer to other YAML tools, and "5e-05" as a
 * string to YAML 1.1 ones: write "4.0" and "5.0e-05". */
static void add_point(char *s, size_t cap)
{
    if (strpbrk(s, ".n")) /* has a point, or is inf or nan */
        return;
    size_t n = strlen(s);
    if (n + 3 > cap)
        return;
    char *e = strpbrk(s, "eE");
    size_t at = e ? (size_t)(e - s) : n;
    memmove(s + at + 2, s + at, n - at + 1);
    memcpy(s + at, ".0", 2);
}

/* The shortest %g text that reads back to v (a float when single), printed
 * without an exponent where %g would use one for a whole number: "10", not
 * "1e+01". */
static const char *shortest(double v, int single, struct num *b)
{
    if (isnan(v))
        return ".nan";
    if (isinf(v))
        return v > 0 ? ".inf" : "-.inf";
    /* at most 17 significant digits and a 3-digit exponent: the texts fit
     * b->s (the lengths are checked so that no compiler need prove it) */
    int maxp = single ? 9 : 17, p = 1, n = 0;
    for (; p < maxp; p++) {
        n = snprintf(b->s, sizeof b->s, "%.*g", p, v);
        if (n > 0 && (size_t)n < sizeof b->s &&
            (single ? strtof(b->s, NULL) == (float)v : strtod(b->s, NULL) == v))
            break;
    }
    char e[48];
    n = snprintf(e, sizeof e, "%.*e", p - 1, v);
    long x = n > 0 && (size_t)n < sizeof e ? strtol(strchr(e, 'e') + 1, NULL, 10) : 0;
    /* more digits stay within v's rounding interval, so still read back to v */
    if (x >= p && x < maxp)
        p = (int)x + 1;
    n = snprintf(b->s, sizeof b->s, "%.*g", p, v);
    if (n < 0 || (size_t)n >= sizeof b->s)
        b->s[0] = '\0'; /* cannot happen: see above */
    if (v == 0 && signbit(v))
        snprintf(b->s, sizeof b->s, "-0");
    add_point(b->s, sizeof b->s);
    return b->s;
}

static const char *f32s(float v, struct num *b) { return shortest(v, 1, b); }

const char *case_yaml_real(double v, char *buf, size_t cap)
{
    struct num b;
    snprintf(buf, cap, "%s", shortest(v, 0, &b));
    return buf;
}

static const char *f64s(double v, struct num *b) { return shortest(v, 0, b); }

static const char *ints(int v, struct num *b)
{
    snprintf(b->s, sizeof b->s, "%d", v);
    return b->s;
}

/* yes/no answers: true and false, other integers as the legacy had them */
static const char *flag(int v, struct num *b)
{
    return v == 0 ? "false" : v == 1 ? "true" : ints(v, b);
}

static const char *enums(enum case_enum e, int v, struct num *b)
{
    const char *n = case_enum_name(e, v);
    return n ? n : ints(v, b);
}

/* The names of an enumeration, for the comments. */
static const char *choices(enum case_enum e, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (const struct case_name *k = case_enum_names(e); k->name && n < cap; k++)
        if (case_enum_name(e, k->value) == k->name)
            n += (size_t)snprintf(buf + n, cap - n, "%s%s", n ? ", " : "", k->name);
    return buf;
}

/* One "key: value  # comment" line after the prefix ("  ", "  - ", ...). */
static void line(struct strbuf *sb, const char *prefix, const char *key, const char *value,
                 const char *comment)
{
    size_t start = sb->len;
    sb_printf(sb, "%s%s:", prefix, key);
    if (value)
        sb_printf(sb, " %s", value);
    if (comment) {
        size_t used = sb->len - start;
        sb_printf(sb, "%*s# %s", used < COMMENT_COL ? (int)(COMMENT_COL - used) : 1, "", comment);
    }
    sb_putc(sb, '\n');
}

static void enum_line(struct strbuf *sb, const char *prefix, const char *key, enum case_enum e,
                      int v, const char *what)
{
    struct num b;
    char names[200], comment[300];
    snprintf(comment, sizeof comment, "%s%s%s", what ? what : "", what ? ": " : "",
             choices(e, names, sizeof names));
    line(sb, prefix, key, enums(e, v, &b), comment);
}

static void f32_line(struct strbuf *sb, const char *prefix, const char *key, float v,
                     const char *comment)
{
    struct num b;
    line(sb, prefix, key, f32s(v, &b), comment);
}

static void f64_line(struct strbuf *sb, const char *prefix, const char *key, double v,
                     const char *comment)
{
    struct num b;
    line(sb, prefix, key, f64s(v, &b), comment);
}

static void int_line(struct strbuf *sb, const char *prefix, const char *key, int v,
                     const char *comment)
{
    struct num b;
    line(sb, prefix, key, ints(v, &b), comment);
}

static void flag_line(struct strbuf *sb, const char *prefix, const char *key, int v,
                      const char *comment)
{
    struct num b;
    line(sb, prefix, key, flag(v, &b), comment);
}

static const char *pair32(float a, float b, char *buf, size_t cap)
{
    struct num x, z;
    snprintf(buf, cap, "[%s, %s]", f32s(a, &x), f32s(b, &z));
    return buf;
}

static const char *pair64(double a, double b, char *buf, size_t cap)
{
    struct num x, z;
    snprintf(buf, cap, "[%s, %s]", f64s(a, &x), f64s(b, &z));
    return buf;
}

static const char *region(const struct sph_case *cs, const struct case_fill *f, char *buf,
                          size_t cap)
{
    struct num a, b, c, d, e, g;
    if (cs->dim == 3)
        snprintf(buf, cap, "{xmin: %s, xmax: %s, ymin: %s, ymax: %s, zmin: %s, zmax: %s}",
                 f64s(f->xmin, &a), f64s(f->xmax, &b), f64s(f->ymin, &e), f64s(f->ymax, &g),
                 f64s(f->zmin, &c), f64s(f->zmax, &d));
    else
        snprintf(buf, cap, "{xmin: %s, xmax: %s, zmin: %s, zmax: %s}", f64s(f->xmin, &a),
                 f64s(f->xmax, &b), f64s(f->zmin, &c), f64s(f->zmax, &d));
    return buf;
}

/* Plain when the name cannot be mistaken for anything else, else quoted. */
static const char *file_name(const char *s, char *buf, size_t cap)
{
    int plain = s[0] != '\0' && s[0] != '-' && s[0] != '.';
    for (const char *p = s; *p && plain; p++)
        plain = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
                *p == '_' || *p == '.' || *p == '-' || *p == '/';
    if (plain) {
        snprintf(buf, cap, "%s", s);
        return buf;
    }
    size_t n = 0;
    buf[n++] = '"';
    for (const char *p = s; *p && n + 4 < cap; p++) {
        if (*p == '"' || *p == '\\')
            buf[n++] = '\\';
        buf[n++] = *p;
    }
    buf[n++] = '"';
    buf[n] = '\0';
    return buf;
}

static void write_options(struct strbuf *sb, const struct sph_case *c)
{
    const char *in = "  ";
    sb_puts(sb, "options:\n");
    enum_line(sb, in, "start", CE_START, c->restart, NULL);
    enum_line(sb, in, "kernel", CE_KERNEL, c->kernel, NULL);
    enum_line(sb, in, "integrator", CE_INTEGRATOR, c->integrator, NULL);
    if (c->integrator == 2)
        int_line(sb, in, "verlet_period", c->verlet_period, "steps between Euler steps");
    enum_line(sb, in, "density_filter", CE_FILTER, c->density_filter, NULL);
    if (c->density_filter > 0)
        int_line(sb, in, "filter_period", c->filter_period, "steps between filter passes");
    enum_line(sb, in, "kernel_correction", CE_KERNEL_CORRECTION, c->kernel_correction, NULL);
    enum_line(sb, in, "viscosity", CE_VISCOSITY, c->viscosity, NULL);
    f32_line(sb, in, "viscosity_value", c->viscosity_value,
             c->viscosity == 1 ? "alpha" : "kinematic viscosity (m^2/s)");
    flag_line(sb, in, "vorticity", c->vorticity, "write the vorticity");
    enum_line(sb, in, "eos", CE_EOS, c->eos, "equation of state");
    f32_line(sb, in, "h_swl", c->h_swl, "depth for the speed of sound (m)");
    if (c->eos == 1 || c->eos == 3)
        f32_line(sb, in, "sound_coef", c->sound_coef, "speed-of-sound coefficient (10 - 40)");
    else
        f32_line(sb, in, "thermal_energy", c->thermal_energy, "initial thermal energy");
    enum_line(sb, in, "boundary", CE_BOUNDARY, c->boundary, NULL);
    if (c->boundary == 1)
        f32_line(sb, in, "wall_viscosity", c->wall_viscosity, "repulsive boundaries");
    else
        int_line(sb, in, "dbc_period", c->dbc_period,
                 "steps between density corrections (1 = none)");
    f32_line(sb, in, "h_coefficient", c->h_coefficient,
             c->dim == 3 ? "h = coefficient * sqrt(dx^2 + dy^2 + dz^2)"
                         : "h = coefficient * sqrt(dx^2 + dz^2)");
    enum_line(sb, in, "riemann", CE_RIEMANN, c->riemann, "Riemann solver");
    if (c->riemann > 0) {
        flag_line(sb, in, "tvd", c->tvd, "TVD reconstruction");
        f32_line(sb, in, "beta_lim", c->beta_lim, "slope limiter");
    }
    enum_line(sb, in, "precision", CE_PRECISION, c->precision, "of the solver's positions");
}

/* Only when an axis is set: a case without physics (every legacy one)
 * converts to the YAML it always did. */
static void write_physics(struct strbuf *sb, const struct sph_case *c)
{
    const struct sph_physics *ph = &c->physics;
    if (!io_physics_any(ph))
        return;
    size_t na, nc;
    const struct case_physics_axis *axes = case_physics_axes(&na);
    const struct case_physics_coef *coefs = case_physics_coefs(&nc);
    const char *in = "  ";
    line(sb, "", "physics", NULL, "beyond the legacy: written to PHYSICS beside INDAT");
    for (size_t i = 0; i < na; i++) {
        struct num b;
        char names[256], comment[320];
        int v = case_physics_axis_value(ph, &axes[i]);
        const char *name = case_physics_name(&axes[i], v);
        snprintf(comment, sizeof comment, "%s: %s", axes[i].what,
                 case_physics_names(&axes[i], ", ", names, sizeof names));
        line(sb, in, axes[i].key, name ? name : ints(v, &b), comment);
        /* its coefficients, where they apply */
        for (size_t k = 0; k < nc; k++)
            if (case_physics_coef_axis(&coefs[k]) == &axes[i] &&
                case_physics_coef_applies(ph, &coefs[k]))
                f64_line(sb, in, coefs[k].key, case_physics_coef_value(ph, &coefs[k]),
                         coefs[k].what);
    }
}

static void write_domain(struct strbuf *sb, const struct sph_case *c)
{
    const char *in = "  ";
    struct num x, y, z;
    char buf[160];
    sb_puts(sb, "domain:\n");
    enum_line(sb, in, "geometry", CE_GEOMETRY, c->geometry, NULL);
    if (c->geometry == GEOM_EXTERNAL)
        return;
    /* 3D keys only in 3D: a 2D case's YAML stays as it was */
    if (c->dim == 3)
        int_line(sb, in, "dimension", 3, "2 (x, z) or 3 (x, y, z)");
    enum_line(sb, in, "lattice", CE_LATTICE, c->lattice, "fluid lattice");
    f32_line(sb, in, "length", c->lx, "LX (m)");
    if (c->dim == 3)
        f32_line(sb, in, "width", c->ly, "LY (m)");
    f32_line(sb, in, "height", c->lz, "LZ (m)");
    f64_line(sb, in, "dx", c->dx, "particle spacing (m)");
    if (c->dim == 3)
        f64_line(sb, in, "dy", c->dy, NULL);
    f64_line(sb, in, "dz", c->dz, NULL);
    if (c->geometry == GEOM_BEACH) {
        f32_line(sb, in, "flat_length", c->flat_length, "flat bed before the beach (m)");
        f32_line(sb, in, "slope", c->slope_deg, "beach slope (degrees)");
    } else if (c->dim == 3) {
        f32_line(sb, in, "slope", c->slope_deg, "floor inclination along x, beta (degrees)");
        f32_line(sb, in, "slope_y", c->slope_y_deg, "floor inclination along y, tita (degrees)");
        flag_line(sb, in, "left_wall", !c->no_left_wall, "false: left out for a wavemaker");
    } else {
        f32_line(sb, in, "slope", c->slope_deg, "floor inclination (degrees)");
    }
    snprintf(buf, sizeof buf, "{x: %s, y: %s, z: %s}", flag(c->periodic[0], &x),
             flag(c->periodic[1], &y), flag(c->periodic[2], &z));
    line(sb, in, "periodic", buf, NULL);
    if (c->boundary_layers > 2)
        int_line(sb, in, "boundary_layers", c->boundary_layers,
                 "walls and bed this many layers thick (the legacy: 2)");
}

static void write_walls(struct strbuf *sb, const struct sph_case *c)
{
    if (!c->walls.n) {
        line(sb, "", "walls", "[]", "internal walls: - {x: X, ztop: Z}");
        return;
    }
    line(sb, "", "walls", NULL, "internal walls (m)");
    for (size_t i = 0; i < c->walls.n; i++) {
        struct num a, b;
        sb_printf(sb, "  - {x: %s, ztop: %s}\n", f64s(c->walls.v[i].x, &a),
                  f64s(c->walls.v[i].ztop, &b));
    }
}

static void write_obstacles(struct strbuf *sb, const struct sph_case *c)
{
    static const char *const corner[4] = {"foot_left", "top_left", "top_right", "foot_right"};
    static const char *const corner_note[4] = {"[x, z] foot of the up-slope (m)",
                                               "start of the top", "end of the top",
                                               "foot of the down-slope"};
    if (!c->obstacles.n) {
        line(sb, "", "obstacles", "[]", NULL);
        return;
    }
    sb_puts(sb, "obstacles:\n");
    for (size_t i = 0; i < c->obstacles.n; i++) {
        const struct case_obstacle *o = &c->obstacles.v[i];
        const char *in = "    ";
        char buf[160];
        enum_line(sb, "  - ", "shape", CE_SHAPE, o->shape, NULL);
        if (c->dim == 3) {
            f64_line(sb, in, "ymin", o->ymin, "y range (m)");
            f64_line(sb, in, "ymax", o->ymax, NULL);
        }
        if (o->shape == OBST_RECT) {
            enum_line(sb, in, "kind", CE_KIND, o->kind, NULL);
            int_line(sb, in, "ndens", o->ndens, "point density: spacing dx/ndens");
            f64_line(sb, in, "xmin", o->xmin, "(m)");
            f64_line(sb, in, "xmax", o->xmax, NULL);
            f64_line(sb, in, "zmin", o->zmin, NULL);
            f64_line(sb, in, "zmax", o->zmax, NULL);
            f32_line(sb, in, "slope", o->slope_deg, "side inclination (degrees, 90 = vertical)");
        } else {
            for (int k = 0; k < 4; k++)
                line(sb, in, corner[k], pair32(o->tx[k], o->tz[k], buf, sizeof buf),
                     corner_note[k]);
        }
    }
}

static void write_wavemakers(struct strbuf *sb, const struct sph_case *c)
{
    if (!c->wavemakers.n) {
        line(sb, "", "wavemakers", "[]", NULL);
        return;
    }
    sb_puts(sb, "wavemakers:\n");
    for (size_t i = 0; i < c->wavemakers.n; i++) {
        const struct case_wavemaker *w = &c->wavemakers.v[i];
        const char *in = "    ";
        char buf[160];
        enum_line(sb, "  - ", "type", CE_PADDLE, w->type, "paddle");
        f32_line(sb, in, "x_centre", w->x_centre, "mean x position (m)");
        if (w->type == 3)
            line(sb, in, "motion_file", file_name(w->file_name, buf, sizeof buf),
                 "lines of time, x, u");
        if (w->type == 2 || w->type == 3)
            f32_line(sb, in, "swl", w->swl, "still-water level at the paddle (m)");
        if (w->type == 2)
            f32_line(sb, in, "flap_length", w->flap_length, "depth of the hinge below the bed (m)");
        if (c->dim == 3) {
            f64_line(sb, in, "ymin", w->ymin, "y range (m)");
            f64_line(sb, in, "ymax", w->ymax, NULL);
        }
        f64_line(sb, in, "zmin", w->zmin, "bottom and top (m)");
        f64_line(sb, in, "zmax", w->zmax, NULL);
        f32_line(sb, in, "t_start", w->t_start, "time the motion starts (s)");
        if (!w->nfreq) {
            line(sb, in, "components", "[]", "wave components");
            continue;
        }
        line(sb, in, "components", NULL,
             w->type == 1 ? "wave components: amplitude (m), period (s), phase, start time (s)"
                          : "wave components: stroke (m), period (s), phase, start time (s)");
        for (int n = 0; n < w->nfreq; n++) {
            const struct case_wave_component *f = &w->freq[n];
            struct num a, p, ph, t;
            sb_printf(sb, "      - {%s: %s, period: %s, phase: %s, t_start: %s}\n",
                      w->type == 1 ? "amplitude" : "stroke",
                      f32s(w->type == 1 ? f->amplitude : f->stroke, &a), f32s(f->period, &p),
                      f32s(f->phase, &ph), f32s(f->t_initial, &t));
        }
    }
}

static void write_gates(struct strbuf *sb, const struct sph_case *c)
{
    if (!c->gates.n) {
        line(sb, "", "gates", "[]", NULL);
        return;
    }
    sb_puts(sb, "gates:\n");
    for (size_t i = 0; i < c->gates.n; i++) {
        const struct case_gate *g = &c->gates.v[i];
        const char *in = "    ";
        char buf[160];
        f64_line(sb, "  - ", "x", g->x, "position (m)");
        f64_line(sb, in, "zmin", g->zmin, "bottom and top (m)");
        f64_line(sb, in, "zmax", g->zmax, NULL);
        line(sb, in, "velocity", pair32(g->vx, g->vz, buf, sizeof buf), "[vx, vz] (m/s)");
        f32_line(sb, in, "t_start", g->t_start, "time the motion starts (s)");
    }
}

static void write_wedge(struct strbuf *sb, const struct sph_case *c)
{
    const struct case_wedge *w = &c->wedge;
    const char *in = "  ";
    line(sb, "", "wedge", NULL, "sliding wedge");
    f32_line(sb, in, "top_above_swl", w->big_delta, "block top above the still-water level (m)");
    f32_line(sb, in, "specific_weight", w->specific_weight, "read, not used");
    f32_line(sb, in, "length", w->length, "(m)");
    f32_line(sb, in, "height", w->height, NULL);
    f32_line(sb, in, "width", w->width, NULL);
    if (c->boundary == 1) {
        f64_line(sb, in, "dx", w->dxw, "particle spacing on the wedge (m)");
        if (c->dim == 3)
            f64_line(sb, in, "dy", w->dyw, NULL);
        f64_line(sb, in, "dz", w->dzw, NULL);
    }
}

static void write_bodies(struct strbuf *sb, const struct sph_case *c)
{
    if (!c->bodies.n) {
        line(sb, "", "bodies", "[]", "floating bodies");
        return;
    }
    line(sb, "", "bodies", NULL, "floating bodies");
    for (size_t i = 0; i < c->bodies.n; i++) {
        const struct case_body *b = &c->bodies.v[i];
        const char *in = "    ";
        char buf[160];
        enum_line(sb, "  - ", "type", CE_BODY, b->type, NULL);
        if (b->type == BODY_SQUARE) {
            f32_line(sb, in, "width", b->xdim, "(m)");
            f32_line(sb, in, "height", b->zdim, NULL);
        } else {
            f32_line(sb, in, "bottom_width", b->antifer_bottom, "(m)");
            f32_line(sb, in, "top_width", b->antifer_top, NULL);
            f32_line(sb, in, "height", b->antifer_height, NULL);
        }
        f32_line(sb, in, "specific_weight", b->specific_weight, "density relative to the water");
        line(sb, in, "bottom_left", pair32(b->x_bottom_left, b->z_bottom_left, buf, sizeof buf),
             "[x, z] (m)");
        line(sb, in, "cog_shift", pair32(b->x_cog_shift, b->z_cog_shift, buf, sizeof buf),
             "[x, z] shift of the centre of gravity (m)");
        line(sb, in, "velocity", pair32(b->u, b->w, buf, sizeof buf), "[u, w] (m/s)");
        f32_line(sb, in, "angle", b->angle_deg, "degrees, anticlockwise");
        f32_line(sb, in, "omega", b->omega, "angular velocity (rad/s)");
        f32_line(sb, in, "friction", b->friction, "friction coefficient");
    }
}

static void write_fluid(struct strbuf *sb, const struct sph_case *c)
{
    const char *in = "  ";
    char buf[256];
    if (c->geometry == GEOM_BEACH) {
        if (c->fill_flat != 1 && c->fill_slope != 1 && c->add_wave != 1)
            return;
        sb_puts(sb, "fluid:\n");
        if (c->fill_flat == 1)
            line(sb, in, "flat", region(c, &c->beach_flat, buf, sizeof buf),
                 "water over the flat bed (m)");
        if (c->fill_slope == 1)
            line(sb, in, "slope", region(c, &c->beach_slope, buf, sizeof buf),
                 "water over the beach (m)");
        if (c->add_wave == 1) {
            const struct case_solitary_wave *w = &c->wave;
            const char *in2 = "    ";
            line(sb, in, "solitary_wave", NULL, NULL);
            f64_line(sb, in2, "xmin", w->xmin, "(m)");
            f64_line(sb, in2, "xmax", w->xmax, NULL);
            f32_line(sb, in2, "ymin", w->ymin, "a 3-D leftover, unused");
            f32_line(sb, in2, "ymax", w->ymax, NULL);
            f64_line(sb, in2, "zmin", w->zmin, NULL);
            f32_line(sb, in2, "depth", w->depth, NULL);
            f32_line(sb, in2, "amplitude", w->amplitude, NULL);
            f32_line(sb, in2, "x_crest", w->x_crest, "crest position (m)");
        }
        return;
    }
    sb_puts(sb, "fluid:\n");
    enum_line(sb, in, "initial", CE_INITIAL, c->initial, NULL);
    if (c->initial == INIT_FILL) {
        flag_line(sb, in, "correct_pressure", c->correct_pressure,
                  "hydrostatic pressure on the boundaries");
        line(sb, in, "regions", NULL, "filled rectangles (m)");
        for (size_t i = 0; i < c->fills.n; i++)
            sb_printf(sb, "    - %s\n", region(c, &c->fills.v[i], buf, sizeof buf));
    } else if (c->initial == INIT_SET) {
        if (!c->set_particles.n) {
            line(sb, in, "particles", "[]", NULL);
            return;
        }
        line(sb, in, "particles", NULL, "position (m) and velocity (m/s)");
        for (size_t i = 0; i < c->set_particles.n; i++) {
            const struct case_set_particle *p = &c->set_particles.v[i];
            struct num x, z, u, w;
            sb_printf(sb, "    - {x: %s, z: %s, u: %s, w: %s}\n", f64s(p->x, &x), f64s(p->z, &z),
                      f32s(p->u, &u), f32s(p->w, &w));
        }
    } else {
        const char *in2 = "    ";
        line(sb, in, "drop", NULL, NULL);
        line(sb, in2, "centre", pair64(c->drop.xc, c->drop.zc, buf, sizeof buf), "[x, z] (m)");
        f64_line(sb, in2, "radius", c->drop.radius, "(m)");
        line(sb, in2, "velocity", pair32(c->drop.u, c->drop.w, buf, sizeof buf),
             "[u, w] (m/s)");
    }
}

static void write_time(struct strbuf *sb, const struct sph_case *c)
{
    const char *in = "  ";
    char buf[160];
    struct num a, b, d;
    sb_puts(sb, "time:\n");
    f32_line(sb, in, "end", c->tmax, "tmax (s)");
    f32_line(sb, in, "output_interval", c->out, "out (s)");
    f32_line(sb, in, "output_start", c->trec_ini, "trec_ini (s)");
    snprintf(buf, sizeof buf, "{interval: %s, start: %s, end: %s}", f32s(c->dtrec_det, &a),
             f32s(c->t_sta_det, &b), f32s(c->t_end_det, &d));
    line(sb, in, "detailed_output", buf, "end < start: none");
    f32_line(sb, in, "dt", c->dt, "initial time step (s)");
    flag_line(sb, in, "variable_dt", c->variable_dt, NULL);
    f32_line(sb, in, "cfl", c->cfl, "Courant number");
}

/* The first answers that the list lengths do not tell (see the reader). */
static void write_legacy(struct strbuf *sb, const struct sph_case *c)
{
    struct {
        const char *key;
        int answer, shown;
    } a[] = {
        {"wall", c->wall_answer, c->geometry == GEOM_BOX && !c->walls.n},
        {"obstacle", c->obstacle_answer, c->geometry != GEOM_EXTERNAL && !c->obstacles.n},
        {"wavemaker", c->wavemaker_answer, c->geometry != GEOM_EXTERNAL && !c->wavemakers.n},
        {"gate", c->gate_answer, c->geometry != GEOM_EXTERNAL && !c->gates.n},
        {"wedge", c->wedge_answer, c->geometry == GEOM_BEACH && !c->has_wedge},
        {"body", c->body_answer, c->geometry != GEOM_EXTERNAL && !c->bodies.n},
        {"fill_flat", c->fill_flat, c->geometry == GEOM_BEACH && c->fill_flat != 1},
        {"fill_slope", c->fill_slope, c->geometry == GEOM_BEACH && c->fill_slope != 1},
        {"solitary_wave", c->add_wave, c->geometry == GEOM_BEACH && c->add_wave != 1},
    };
    sb_puts(sb, "legacy:\n");
    int_line(sb, "  ", "compiler", c->compiler, "the legacy makefile's compiler (ignored)");
    int any = 0;
    for (size_t k = 0; k < sizeof a / sizeof a[0]; k++) {
        if (!a[k].shown || a[k].answer == 0)
            continue;
        if (!any)
            line(sb, "  ", "answers", NULL, "'no' answers other than 0, kept for the files");
        any = 1;
        int_line(sb, "    ", a[k].key, a[k].answer, NULL);
    }
}

void case_write_yaml(struct strbuf *sb, const struct sph_case *c)
{
    const char *base = strrchr(c->source, '/');
    base = base ? base + 1 : c->source;
    sb_printf(sb,
              "# SPHysics case for sphgen, converted from %s by sphgen --to-yaml.\n"
              "# Keys, values and defaults: README.md, \"YAML case files\".\n",
              base);
    write_options(sb, c);
    write_physics(sb, c);
    write_domain(sb, c);
    if (c->geometry != GEOM_EXTERNAL) {
        if (c->geometry == GEOM_BOX)
            write_walls(sb, c);
        write_obstacles(sb, c);
        write_wavemakers(sb, c);
        write_gates(sb, c);
        if (c->geometry == GEOM_BEACH && c->has_wedge)
            write_wedge(sb, c);
        write_bodies(sb, c);
        write_fluid(sb, c);
    }
    write_time(sb, c);
    write_legacy(sb, c);
}
