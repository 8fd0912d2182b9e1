#include "load.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "capacity.h"
#include "cells.h"
#include "eos/eos.h"
#include "fileio.h"
#include "io_h5.h"
#include "io_indat.h"
#include "io_objects.h"
#include "io_part.h"
#include "io_physics.h"
#include "io_restart.h"
#include "boundary/mdbc.h"
#include "boundary/normals.h"
#include "diffusion/density_diffusion.h"
#include "io_normals.h"
#include "integrator/integrator.h"
#include "objects/body.h"
#include "objects/objects.h"
#include "objects/paddle.h"
#include "io_paddle_motion.h"
#include "io_wedge_motion.h"
#include "objects/wedge.h"
#include "options_table.h"
#include "particles.h"
#include "resume.h"

struct indat_ctx {
    const char *path;
    const int *lines;
};

static int line_of(const char *key)
{
    for (int i = 0; i < IO_INDAT_NFIELDS; i++)
        if (!strcmp(io_indat_fields[i].key, key))
            return i;
    return 0;
}

static enum sph_status bad_int(const struct indat_ctx *x, const char *key, const char *what, int v,
                               struct sph_err *err)
{
    return sph_fail(err, SPH_EINPUT, "%s:%d: %s: expected %s, got '%d'", x->path,
                    x->lines[line_of(key)], key, what, v);
}

static enum sph_status bad_real(const struct indat_ctx *x, const char *key, const char *what,
                                double v, struct sph_err *err)
{
    return sph_fail(err, SPH_EINPUT, "%s:%d: %s: expected %s, got '%.9g'", x->path,
                    x->lines[line_of(key)], key, what, v);
}

static int positive(double v) { return isfinite(v) && v > 0; }

/* What this solver implements; anything else is refused, naming the field. */
static enum sph_status check_indat(const struct indat_ctx *x, const struct sph_indat *d,
                                   struct sph_err *err)
{
    for (int a = 0; a < SPH_OPTION_NAXES; a++) {
        const struct sph_option_axis *ax = &sph_option_axes[a];
        const int v = *(const int *)((const char *)d + ax->indat_offset);
        const struct sph_axis_member *m = sph_option_member((enum sph_option_axis_id)a, v);
        if (m && m->solver)
            continue;
        char expected[256];
        sph_option_expected((enum sph_option_axis_id)a, expected, sizeof expected);
        if (!m)
            return bad_int(x, ax->key, expected, v, err);
        return sph_fail(err, SPH_EINPUT,
                        "%s:%d: %s: expected %s, got '%d' (%s %s: not implemented%s yet)",
                        x->path, x->lines[line_of(ax->key)], ax->key, expected, v, m->text,
                        ax->what, SPH_DIM == 3 ? " in 3D" : "");
    }
    if (d->i_densityFilter > 0 && d->ndt_FilterPerform < 1)
        return bad_int(x, "ndt_FilterPerform", "a filter period >= 1 step", d->ndt_FilterPerform,
                       err);
    if (d->iBC == 2 && d->ndt_DBCPerform < 1)
        return bad_int(x, "ndt_DBCPerform", "a correction period >= 1 step", d->ndt_DBCPerform, err);
    if (d->i_algorithm == INTEGRATOR_VERLET && d->ndt_VerletPerform < 1)
        return bad_int(x, "ndt_VerletPerform", "a period >= 1 step between Verlet's Euler steps",
                       d->ndt_VerletPerform, err);
#if SPH_DIM == 3
    if (d->i_periodicOBs[0] != 0)
        return bad_int(x, "i_periodicOBs(1)", "0 (periodicity is not implemented in 3D yet)",
                       d->i_periodicOBs[0], err);
    if (d->i_periodicOBs[1] != 0)
        return bad_int(x, "i_periodicOBs(2)", "0 (periodicity is not implemented in 3D yet)",
                       d->i_periodicOBs[1], err);
    if (d->i_vort != 0)
        return bad_int(x, "i_vort", "0 (the VORT files are 2D only)", d->i_vort, err);
    if (!(d->dy > 0))
        return bad_real(x, "dy", "a particle spacing in y > 0 (a 3D case)", d->dy, err);
#else
    if (d->i_periodicOBs[0] != 0 && d->i_periodicOBs[0] != 1)
        return bad_int(x, "i_periodicOBs(1)", "0 or 1 (periodic in x)", d->i_periodicOBs[0], err);
    if (d->i_periodicOBs[1] != 0)
        return bad_int(x, "i_periodicOBs(2)", "0 (a 2D case has no y direction)",
                       d->i_periodicOBs[1], err);
#endif
    if (d->i_periodicOBs[2] != 0)
        return bad_int(x, "i_periodicOBs(3)",
                       "0 (periodicity in z is not implemented, as in the legacy solver)",
                       d->i_periodicOBs[2], err);
    if (d->i_vort != 0 && d->i_vort != 1)
        return bad_int(x, "i_vort", "0 or 1 (write VORT files)", d->i_vort, err);
    if (d->i_restartRun < 0 || d->i_restartRun > 3)
        return bad_int(x, "i_restartRun", "0, 1, 2 or 3", d->i_restartRun, err);
    if (d->np < 1)
        return bad_int(x, "np", "a particle count >= 1", d->np, err);
    if (d->nb < 0 || d->nb > d->np)
        return bad_int(x, "nb", "a boundary count between 0 and np", d->nb, err);
    if (d->nbf < 0 || d->nbf > d->nb)
        return bad_int(x, "nbf", "a fixed-boundary count between 0 and nb", d->nbf, err);
    if (!positive(d->h))
        return bad_real(x, "h", "a smoothing length > 0", d->h, err);
    if (!positive(d->dt))
        return bad_real(x, "dt", "a time step > 0", d->dt, err);
    if (!positive(d->out))
        return bad_real(x, "out", "an output interval > 0", d->out, err);
    if (!isfinite(d->tmax))
        return bad_real(x, "tmax", "a finite end time", d->tmax, err);
    if (d->ivar_dt == 1 && !positive(d->CFL_number))
        return bad_real(x, "CFL_number", "a Courant number > 0", d->CFL_number, err);
    if (!positive(d->rho0))
        return bad_real(x, "rho0", "a density > 0", d->rho0, err);
    if (!positive(d->B))
        return bad_real(x, "B", "a Tait constant > 0", d->B, err);
    /* the Tait exponent is taken to the nearest integer (eos_tait.h) */
    if (!isfinite(d->gamma) || fabs(d->gamma) >= 63.5)
        return bad_real(x, "gamma", "an equation-of-state exponent between -63 and 63", d->gamma,
                        err);
    if (!isfinite(d->viscos_val) || d->viscos_val < 0)
        return bad_real(x, "viscos_val", "a viscosity >= 0", d->viscos_val, err);
    if (d->iRiemannSolver != 0) {
        /* what the legacy generator lets the Riemann formulations run with */
        if (d->iBC != 1)
            return bad_int(x, "iBC",
                           "1 (repulsive boundaries: the Riemann formulations run with them)",
                           d->iBC, err);
        if (d->i_algorithm != 1 && d->i_algorithm != 3)
            return bad_int(x, "i_algorithm",
                           "1 (predictor-corrector) or 3 (symplectic) with a Riemann solver",
                           d->i_algorithm, err);
        if (d->i_kernelcorrection != 0)
            return bad_int(x, "i_kernelcorrection", "0 (none) with a Riemann solver",
                           d->i_kernelcorrection, err);
        if (d->i_viscos != 2)
            return bad_int(x, "i_viscos", "2 (laminar) with a Riemann solver", d->i_viscos, err);
        if (d->iTVD != 0 && d->iTVD != 1)
            return bad_int(x, "iTVD", "0 (first order) or 1 (MUSCL with the beta-minmod limiter)",
                           d->iTVD, err);
        if (d->iTVD == 1 && !(isfinite(d->beta_lim) && d->beta_lim >= 1 && d->beta_lim <= 2))
            return bad_real(x, "beta_lim", "a limiter parameter between 1 and 2", d->beta_lim,
                            err);
    }
    if (!isfinite(d->trec_ini) || !isfinite(d->dtrec_det) || !isfinite(d->t_sta_det) ||
        !isfinite(d->t_end_det))
        return bad_real(x, "trec_ini", "finite output times", d->trec_ini, err);
    return SPH_OK;
}

#if SPH_SPECIALISED
static enum sph_status specialised_mismatch(const struct indat_ctx *x, const char *key,
                                            const char *macro, int built, int got,
                                            struct sph_err *err)
{
    return sph_fail(err, SPH_EINPUT,
                    "%s:%d: %s: this solver was specialised for %d (%s in its sph_options.h), "
                    "the case has '%d'; run it with the generic sphsolve or rebuild (sphrun "
                    "does both)",
                    x->path, x->lines[line_of(key)], key, built, macro, got);
}

/* A solver specialised at compile time runs only cases with its options. */
static enum sph_status check_specialised(const struct indat_ctx *x, const struct sph_indat *d,
                                         struct sph_err *err)
{
    for (int a = 0; a < SPH_OPTION_NAXES; a++) {
        const struct sph_option_axis *ax = &sph_option_axes[a];
        const int got = *(const int *)((const char *)d + ax->indat_offset);
        const int built = *(const int *)((const char *)&sph_built_options + ax->option_offset);
        if (got != built)
            return specialised_mismatch(x, ax->key, ax->macro, built, got, err);
    }
    const struct {
        const char *key, *macro;
        int built, got, applies;
    } o[] = {
        {"ndt_FilterPerform", "SPH_FILTER_PERIOD", SPH_FILTER_PERIOD, d->ndt_FilterPerform,
         d->i_densityFilter > 0},
        {"ndt_DBCPerform", "SPH_DBC_PERIOD", SPH_DBC_PERIOD, d->ndt_DBCPerform, d->iBC == 2},
        {"ndt_VerletPerform", "SPH_VERLET_PERIOD", SPH_VERLET_PERIOD, d->ndt_VerletPerform,
         d->i_algorithm == INTEGRATOR_VERLET},
        {"i_periodicOBs(1)", "SPH_PERIODIC_X", SPH_PERIODIC_X, d->i_periodicOBs[0], 1},
    };
    for (size_t i = 0; i < sizeof o / sizeof o[0]; i++)
        if (o[i].applies && o[i].built != o[i].got)
            return specialised_mismatch(x, o[i].key, o[i].macro, o[i].built, o[i].got, err);
    return SPH_OK;
}
#endif

static void take_indat(struct sph_run *run, const struct sph_indat *d)
{
    struct sph_options *o = &run->opt;
    for (int a = 0; a < SPH_OPTION_NAXES; a++)
        *(int *)((char *)o + sph_option_axes[a].option_offset) =
            *(const int *)((const char *)d + sph_option_axes[a].indat_offset);
    o->filter_period = d->ndt_FilterPerform;
    o->dbc_period = d->ndt_DBCPerform;
    o->verlet_period = d->ndt_VerletPerform;
    o->periodic_x = d->i_periodicOBs[0] == 1;
    struct sph_params *k = &run->par;
    k->np = d->np;
    k->nb = d->nb;
    k->nbf = d->nbf;
    k->lattice = d->lattice;
    k->variable_dt = d->ivar_dt == 1;
    k->restart = d->i_restartRun;
    k->vorticity = d->i_vort;
    k->h_swl = d->h_SWL;
    k->tvd = d->iRiemannSolver != 0 && d->iTVD == 1;
    k->beta_lim = d->beta_lim;
    k->B = d->B;
    k->gamma = d->gamma;
    k->coef = d->coef;
    k->eps = d->eps;
    k->rho0 = d->rho0;
    k->viscos_val = d->viscos_val;
    k->visc_wall = d->visc_wall;
    k->vlx = d->vlx;
    k->vlz = d->vlz;
    k->dx0 = (sph_real)d->dx;
    k->dz0 = (sph_real)d->dz;
    SPH_3D(k->vly = d->vly; k->dy0 = (sph_real)d->dy;)
    k->h = d->h;
    k->dt_initial = d->dt;
    k->tmax = d->tmax;
    k->out = d->out;
    k->trec_ini = d->trec_ini;
    k->dtrec_det = d->dtrec_det;
    k->t_sta_det = d->t_sta_det;
    k->t_end_det = d->t_end_det;
    k->cfl = d->CFL_number;
}

/* Reads an optional feature file: a missing one means "no such object". */
static enum sph_status read_optional(struct sph_run *run, const char *name, char **text,
                                     size_t *len, char **path, struct sph_err *err)
{
    *path = sph_path_join(run->dir, name);
    if (!*path)
        return sph_fail(err, SPH_EFAIL, "out of memory");
    *text = NULL;
    *len = 0;
    enum sph_status st = sph_read_file(*path, text, len, err);
    if (st == SPH_EINPUT) { /* absent */
        *text = NULL;
        return SPH_OK;
    }
    return st;
}

/* PHYSICS beside INDAT (formats/io_physics.h): its axes into run->opt,
 * refused by name where this solver lacks a member; without the file, the
 * legacy numerics. Before params_derive: the terms' constants follow it
 * (diffusion_setup, after params_derive). */
static enum sph_status load_physics(struct sph_run *run, char **path, struct sph_err *err)
{
    char *text;
    size_t len;
    struct sph_physics *ph = &run->physics;
    io_physics_defaults(ph);
    enum sph_status st = read_optional(run, IO_PHYSICS_NAME, &text, &len, path, err);
    if (!st && text)
        st = io_physics_read(text, len, *path, ph, err);
    free(text);
#define LOAD_PHYSICS_CHECK(AXIS, field, key, what, LIST)                                          \
    if (!st && !SPH_AXIS_IMPLEMENTS(LIST, ph->field)) {                                           \
        const char *name_ = "?", *text_ = "?";                                                    \
        LIST(LOAD_PHYSICS_NAME, ph->field)                                                        \
        st = sph_fail(err, SPH_EINPUT, "%s: %s: %s (%s %s): not implemented%s yet", *path, key,   \
                      name_, text_, what, SPH_DIM == 3 ? " in 3D" : "");                          \
    }
#define LOAD_PHYSICS_NAME(v, NAME, name, value, text, SOLVER)                                     \
    if ((v) == (value)) {                                                                         \
        name_ = #name;                                                                            \
        text_ = text;                                                                             \
    }
    SPH_PHYSICS_AXES(LOAD_PHYSICS_CHECK)
#undef LOAD_PHYSICS_CHECK
#undef LOAD_PHYSICS_NAME
#if SPH_LEGACY_EXACT
    if (!st && io_physics_any(ph))
        st = sph_fail(err, SPH_EINPUT,
                      "%s: this legacy-exact build runs the legacy's numerics only (it has none "
                      "of PHYSICS's terms); run the case with sphsolve",
                      *path);
#endif
    if (!st && ph->density_diffusion != DENSITY_DIFFUSION_NONE &&
        SPH_OPT(run, riemann) != RIEMANN_NONE)
        st = sph_fail(err, SPH_EINPUT,
                      "%s: density_diffusion: not with a Riemann solver (iRiemannSolver in "
                      "INDAT): its sweep has no diffusion term",
                      *path);
    if (!st && ph->shifting != SHIFTING_NONE &&
        (SPH_OPT(run, riemann) != RIEMANN_NONE || SPH_OPT(run, periodic_x)))
        st = sph_fail(err, SPH_EINPUT, "%s: shifting: not implemented yet with %s", *path,
                      SPH_OPT(run, periodic_x) ? "x-periodicity" : "a Riemann solver");
#if SPH_SPECIALISED
#define LOAD_PHYSICS_BUILT(AXIS, field, key, what, LIST)                                          \
    if (!st && ph->field != sph_built_options.field)                                              \
        st = sph_fail(err, SPH_EINPUT,                                                            \
                      "%s: %s: this solver was specialised for %d (SPH_" #AXIS " in its "         \
                      "sph_options.h), the case has %d; run it with the generic sphsolve or "     \
                      "rebuild (sphrun does both)",                                               \
                      *path, key, sph_built_options.field, ph->field);
    SPH_PHYSICS_AXES(LOAD_PHYSICS_BUILT)
#undef LOAD_PHYSICS_BUILT
#endif
    if (st)
        return st;
#define LOAD_PHYSICS_TAKE(AXIS, field, key, what, LIST) run->opt.field = ph->field;
    SPH_PHYSICS_AXES(LOAD_PHYSICS_TAKE)
#undef LOAD_PHYSICS_TAKE
    run->par.dd_delta = (sph_real)ph->dd_delta;
    run->par.shift_coeff = (sph_real)ph->shift_coeff;
    /* the settings as text, for the snapshot's check of a resumed run */
    struct strbuf sb;
    sb_init(&sb);
    if (io_physics_any(ph))
        io_physics_write(&sb, ph);
    if (sb.oom) {
        sb_free(&sb);
        return sph_fail(err, SPH_EFAIL, "out of memory");
    }
    free(run->physics_text);
    run->physics_text = sb.data;
    run->physics_len = sb.len;
    return SPH_OK;
}

/* One paddle of `wavemakers` (or `wavemaker`) as a moving object. */
static enum sph_status add_paddle(struct sph_run *run, const struct sph_wavemaker_file *w,
                                  const char *path, size_t which, struct sph_err *err)
{
    const struct sph_params *k = &run->par;
    if (w->first < k->nbf + 1 || w->last > k->nb || w->first > w->last)
        return sph_fail(err, SPH_EINPUT,
                        "%s: paddle %zu: nwavemaker_ini..nwavemaker_end: expected a range within "
                        "the moving boundaries %d..%d, got '%d..%d'",
                        path, which, k->nbf + 1, k->nb, w->first, w->last);
    if (w->type < 1 || w->type > 3)
        return sph_fail(err, SPH_EINPUT,
                        "%s: paddle %zu: i_paddleType: expected 1 (piston), 2 (piston-flap) or 3 "
                        "(prescribed motion), got '%d'",
                        path, which, w->type);
    if (w->type != 3 && w->nfreq < 1)
        return sph_fail(err, SPH_EINPUT,
                        "%s: paddle %zu: Nfreq: expected at least one wave component for a %s, "
                        "got %d",
                        path, which, w->type == 1 ? "piston" : "piston-flap", w->nfreq);
    for (int f = 0; w->type != 3 && f < w->nfreq; f++)
        if (!(w->freq[f].period > 0))
            return sph_fail(err, SPH_EINPUT,
                            "%s: paddle %zu: Period of component %d: expected a period > 0 s, "
                            "got '%g'",
                            path, which, f + 1, (double)w->freq[f].period);
    struct sph_object o = {.kind = OBJECT_PADDLE, .first = w->first, .last = w->last};
    struct sph_paddle *d = &o.u.paddle;
    d->type = w->type;
    d->x_centre = (sph_real)w->x_centre;
    d->swl = (sph_real)w->swl;
    d->flap_length = (sph_real)w->flap_length;
    d->stroke = (sph_real)w->stroke;
    d->nfreq = w->nfreq;
    const size_t m = (size_t)w->nfreq + 2, np = (size_t)(w->last - w->first + 1);
    d->amp = calloc(3 * m, sizeof *d->amp);
    d->x0 = malloc(np * sizeof *d->x0);
    enum sph_status st = SPH_OK;
    if (!d->amp || !d->x0) {
        st = sph_fail(err, SPH_EFAIL, "out of memory");
        goto fail;
    }
    d->period = d->amp + m;
    d->t_start = d->period + m;
    for (int f = 1; f <= w->nfreq; f++) {
        d->amp[f] = (sph_real)w->freq[f - 1].amplitude;
        d->period[f] = (sph_real)w->freq[f - 1].period;
        d->t_start[f] = (sph_real)w->freq[f - 1].t_initial;
    }
    if (w->nfreq >= 1) {
        d->amp[m - 1] = d->amp[m - 2];
        d->period[m - 1] = d->period[m - 2];
    }
    d->t_start[m - 1] = R(100.0) * k->tmax;
    d->ind[0] = 0;
    d->ind[1] = 1;
    for (size_t i = 0; i < np; i++)
        d->x0[i] = run->p.x[run->p.slot[(size_t)w->first - 1 + i]];
    if (w->type == 3) {
        char *mpath = sph_path_join(run->dir, w->file_name), *text = NULL;
        size_t len = 0;
        struct sph_paddle_motion mo = {0};
        if (!mpath)
            st = sph_fail(err, SPH_EFAIL, "out of memory");
        if (!st && (st = sph_read_file(mpath, &text, &len, err)))
            sph_err_prefix(err, "%s: paddle %zu: paddle_fileName names its motion file", path,
                           which);
        if (!st)
            st = io_paddle_motion_read(text, len, mpath, &mo, err);
        if (!st && !(d->motion_t = malloc(3 * mo.n * sizeof *d->motion_t)))
            st = sph_fail(err, SPH_EFAIL, "out of memory for %zu paddle records", mo.n);
        if (!st) {
            d->motion_n = mo.n;
            d->motion_x = d->motion_t + mo.n;
            d->motion_u = d->motion_x + mo.n;
            for (size_t r = 0; r < mo.n; r++) {
                d->motion_t[r] = (sph_real)mo.t[r];
                d->motion_x[r] = (sph_real)mo.x[r];
                d->motion_u[r] = (sph_real)mo.u[r];
            }
        }
        io_paddle_motion_free(&mo);
        free(text);
        free(mpath);
        if (st)
            goto fail;
    }
    if ((st = objects_add(run, &o, err)))
        goto fail;
    return SPH_OK;
fail:
    paddle_free(&o);
    return st;
}

/* The paddles: sphysics-c's `wavemakers` (every paddle) where sphgen wrote
 * it, else the legacy's `wavemaker` (its first). */
static enum sph_status load_paddles(struct sph_run *run, struct sph_err *err)
{
    char *text, *path;
    size_t len, n = 0;
    struct sph_wavemaker_file *w = NULL, one;
    enum sph_status st = read_optional(run, "wavemakers", &text, &len, &path, err);
    if (!st && text) {
        st = io_wavemakers_read(text, len, path, &w, &n, err);
        for (size_t i = 0; !st && i < n; i++)
            st = add_paddle(run, &w[i], path, i + 1, err);
        io_wavemakers_free(w, n);
        free(text);
        free(path);
        return st;
    }
    free(path);
    if (st)
        return st;
    if ((st = read_optional(run, "wavemaker", &text, &len, &path, err)) || !text) {
        free(path);
        return st;
    }
    st = io_wavemaker_read(text, len, path, &one, err);
    if (!st) {
        if (one.flag == 1 && !one.present)
            st = sph_fail(err, SPH_EINPUT,
                          "%s:1: wavemaker flag: 1 asks for a paddle, but no paddle block "
                          "follows",
                          path);
        else if (one.flag == 1)
            st = add_paddle(run, &one, path, 1, err);
        io_wavemaker_free(&one);
    }
    free(text);
    free(path);
    return st;
}

/* The sliding wedge: every moving boundary, driven by the motion table
 * the legacy reads by its fixed name beside the case's files. */
#define WEDGE_MOTION_FILE "Benchmark_4_run30.txt"
static enum sph_status add_wedge(struct sph_run *run, const struct sph_wedge_file *f,
                                 const char *path, struct sph_err *err)
{
    const struct sph_params *k = &run->par;
    if (k->nb <= k->nbf)
        return sph_fail(err, SPH_EINPUT,
                        "%s:1: iopt_RaichlenWedge: 1 asks for a sliding wedge, but the case has "
                        "no moving boundary particles (nb = nbf = %d)",
                        path, k->nbf);
    char *mpath = sph_path_join(run->dir, WEDGE_MOTION_FILE), *text = NULL;
    size_t len = 0;
    struct sph_wedge_motion mo = {0};
    struct sph_object o = {.kind = OBJECT_WEDGE, .first = k->nbf + 1, .last = k->nb};
    struct sph_wedge *w = &o.u.wedge;
    const size_t np = (size_t)(k->nb - k->nbf);
    enum sph_status st = SPH_OK;
    if (!mpath) {
        st = sph_fail(err, SPH_EFAIL, "out of memory");
        goto out;
    }
    if ((st = sph_read_file(mpath, &text, &len, err))) {
        sph_err_prefix(err, "%s:1: a sliding wedge needs its motion table " WEDGE_MOTION_FILE
                       " beside it",
                       path);
        goto out;
    }
    if ((st = io_wedge_motion_read(text, len, mpath, &mo, err)))
        goto out;
    w->slope = (sph_real)f->bed_slope;
    w->t = malloc(2 * mo.n * sizeof *w->t);
    w->x0 = malloc(2 * np * sizeof *w->x0);
    if (!w->t || !w->x0) {
        st = sph_fail(err, SPH_EFAIL, "out of memory for the wedge");
        goto out;
    }
    w->n = mo.n;
    w->x = w->t + mo.n;
    w->z0 = w->x0 + np;
    for (size_t r = 0; r < mo.n; r++) {
        w->t[r] = (sph_real)mo.t[r];
        w->x[r] = (sph_real)mo.x_cm[r] * R(0.01); /* cm to m */
    }
    /* in working precision, as the legacy keeps them */
    for (size_t m = 0; m < np; m++) {
        const size_t i = (size_t)run->p.slot[(size_t)k->nbf + m];
        w->x0[m] = (sph_real)run->p.x[i];
        w->z0[m] = (sph_real)run->p.z[i];
    }
    if ((st = objects_add(run, &o, err)))
        goto out;
    o.u.wedge = (struct sph_wedge){0}; /* the list owns it now */
out:
    wedge_free(&o);
    io_wedge_motion_free(&mo);
    free(text);
    free(mpath);
    return st;
}

/* whether the case directory holds a file of this name */
static int file_exists_in(const struct sph_run *run, const char *name)
{
    char *path = sph_path_join(run->dir, name);
    const int e = path && sph_path_exists(path);
    free(path);
    return e;
}

/* A legacy restart takes the bodies from Floating_Bodies.RESTART, which
 * every output rewrites: where the earlier run went on past the PART file
 * the restart starts from (its EPART differs from that PART), the bodies
 * start from a later state than the fluid, as in the legacy. Said, not
 * refused: it is the legacy's workflow. */
static void warn_bodies_later(const struct sph_run *run)
{
    char name[32];
    snprintf(name, sizeof name, "PART_%04d", run->ngrab);
    char *a = sph_path_join(run->dir, name), *b = sph_path_join(run->dir, "EPART");
    char *ta = NULL, *tb = NULL;
    size_t na = 0, nb = 0;
    struct sph_err e;
    if (a && b && sph_read_file(a, &ta, &na, &e) == SPH_OK &&
        sph_read_file(b, &tb, &nb, &e) == SPH_OK && (na != nb || memcmp(ta, tb, na)) && !run->quiet)
        fprintf(stderr,
                "sphsolve: warning: %s: Floating_Bodies.RESTART holds the bodies as the earlier "
                "run ended (its EPART), not at %s where this restart starts (as in the legacy); "
                "the bodies start from a later state than the fluid. An earlier run stopped "
                "right after %s, or one continued with --resume, has none of this\n",
                run->dir, name, name);
    free(ta);
    free(tb);
    free(a);
    free(b);
}

static enum sph_status load_objects(struct sph_run *run, struct sph_err *err)
{
    char *text, *path;
    size_t len;
    enum sph_status st;
    struct sph_params *k = &run->par;

    if ((st = read_optional(run, "gate", &text, &len, &path, err)))
        goto out;
    if (text) {
        struct sph_gate_file g;
        st = io_gate_read(text, len, path, &g, err);
        if (!st && g.flag == 1 && g.n > 0) {
            const struct sph_gate_block *b = &g.gates[0];
            if (b->first < k->nbf + 1 || b->last > k->nb || b->first > b->last + 1)
                st = sph_fail(err, SPH_EINPUT,
                              "%s:2: gate particles: expected a range within the moving "
                              "boundaries %d..%d, got '%d..%d'",
                              path, k->nbf + 1, k->nb, b->first, b->last);
            if (!st) {
                const struct sph_object o = {
                    .kind = OBJECT_GATE, .first = b->first, .last = b->last,
                    .u.gate = {b->vx, b->vz, b->t_start}};
                st = objects_add(run, &o, err);
            }
        }
        io_gate_free(&g);
        free(text);
    }
    free(path);
    if (st)
        return st;

    if ((st = load_paddles(run, err)))
        return st;

    if ((st = read_optional(run, "Tsunami_Landslide.txt", &text, &len, &path, err)))
        goto out;
    if (text) {
        struct sph_wedge_file w;
        st = io_wedge_read(text, len, path, &w, err);
        if (!st && w.flag == 1)
            st = add_wedge(run, &w, path, err);
        free(text);
    }
    free(path);
    if (st)
        return st;

    /* the bodies' state where the last run stopped, on a legacy restart */
    const int restarted = run->par.restart >= 1 && run->itime > 0;
    const char *bodies = restarted ? "Floating_Bodies.RESTART" : "Floating_Bodies.txt";
    if ((st = read_optional(run, bodies, &text, &len, &path, err)))
        goto out;
    k->nbfm = 0;
    if (text) {
        struct sph_bodies_file b;
        st = io_bodies_read(text, len, path, &b, err);
        if (st == SPH_EINPUT && strstr(err->msg, "nbfm:")) {
            st = SPH_OK; /* a bare flag line is fine */
            b = (struct sph_bodies_file){0};
        }
        const int integ = SPH_OPT(run, integrator);
        if (!st && b.flag == 1 && SPH_OPT(run, riemann) != RIEMANN_CONSERVATIVE &&
            SPH_OPT(run, boundary) != BOUNDARY_DYNAMIC)
            st = sph_fail(err, SPH_EINPUT,
                          "%s:1: iopt_FloatingBodies: floating bodies with repulsive boundaries "
                          "run with the conservative Riemann formulation (iRiemannSolver = 1) in "
                          "this version; expected 0, got '1'",
                          path);
        if (!st && b.flag == 1 && integ != INTEGRATOR_PREDICTOR_CORRECTOR &&
            integ != INTEGRATOR_SYMPLECTIC)
            st = sph_fail(err, SPH_EINPUT,
                          "%s:1: iopt_FloatingBodies: floating bodies move with the "
                          "predictor-corrector or the symplectic integrator (INDAT i_algorithm 1 "
                          "or 3; the legacy's Verlet never moves them, its Beeman by half a "
                          "step); expected 0, got '1'",
                          path);
        if (!st)
            st = bodies_init(run, &b, path, err);
        if (!st && run->bodies.n > 0)
            k->nbfm = run->bodies.nbfm;
        if (!st && run->bodies.n > 0 && restarted && !run->resume)
            warn_bodies_later(run);
        io_bodies_free(&b);
        free(text);
    } else if (restarted && file_exists_in(run, "Floating_Bodies.txt")) {
        st = sph_fail(err, SPH_EINPUT,
                      "%s: a restart of a run with floating bodies needs the bodies' state "
                      "the earlier run wrote (Floating_Bodies.RESTART)",
                      run->dir);
    }
    free(path);
    if (st)
        return st;
    run->moving_objects |= run->bodies.n > 0;
#if SPH_DIM == 3
    if (run->objects.n > 0 || run->bodies.n > 0)
        return sph_fail(err, SPH_EINPUT,
                        "%s: the case has moving boundaries (a gate, wavemaker, wedge or "
                        "floating bodies): not implemented in 3D yet",
                        run->dir);
#endif
    return SPH_OK;
out:
    free(path);
    return st;
}

/* Repulsive boundaries: the walls' neighbour lists from NORMALS.init (its
 * normals are recomputed from the positions, as the legacy does). */
static enum sph_status load_walls(struct sph_run *run, struct sph_err *err)
{
    if (SPH_OPT(run, boundary) != BOUNDARY_REPULSIVE)
        return SPH_OK;
    char *path = sph_path_join(run->dir, "NORMALS.init"), *text = NULL;
    if (!path)
        return sph_fail(err, SPH_EFAIL, "out of memory");
    size_t len = 0, n = 0;
    struct sph_normal *rows = NULL;
    int *prev = NULL, *next = NULL;
    const int nb = run->par.nb;
    enum sph_status st = sph_read_file(path, &text, &len, err);
    if (st)
        sph_err_prefix(err, "repulsive boundaries (iBC = 1) need NORMALS.init");
    if (!st)
        st = io_normals_read(text, len, path, nb, &rows, &n, err);
    if (!st && (!(prev = malloc((n ? n : 1) * sizeof *prev)) ||
                !(next = malloc((n ? n : 1) * sizeof *next))))
        st = sph_fail(err, SPH_EFAIL, "out of memory");
    /* The legacy generator points the wedge's last particle at the
     * particle after it, the first fluid particle, and the legacy's normal
     * there leans towards that particle's start-up position: legacy-exact
     * does the same; the default build ends the wall there instead. */
    const int last = SPH_LEGACY_EXACT ? run->par.np : nb;
    for (size_t i = 0; !st && i < n; i++) {
        int pv = rows[i].prev, nx = rows[i].next;
        if (!SPH_LEGACY_EXACT && pv == nb + 1)
            pv = (int)i + 1;
        if (!SPH_LEGACY_EXACT && nx == nb + 1)
            nx = (int)i + 1;
        if (pv < 1 || pv > last || nx < 1 || nx > last)
            st = sph_fail(err, SPH_EINPUT,
                          "%s:%zu: neighbours: expected particles 1..%d, got '%d %d'", path,
                          i + 1, last, rows[i].prev, rows[i].next);
        else {
            prev[i] = pv - 1;
            next[i] = nx - 1;
        }
    }
    if (!st)
        st = normals_init(run, prev, next, err);
    free(prev);
    free(next);
    free(rows);
    free(text);
    free(path);
    return st;
}

/* Snapshot `number` of the HDF5 run file at h5 (path is a name for the
 * messages), at the precision it was written in. */
static enum sph_status read_h5_snapshot(const char *h5, const char *path, int number, int np,
                                        struct io_part *in, struct sph_err *err)
{
    struct io_h5_reader *r;
    enum sph_status st = io_h5_open_dim(&r, h5, SPH_DIM, err);
    if (st)
        return st;
    size_t i = 0, n = io_h5_count(r);
    while (i < n && io_h5_snapshot(r, i)->number != number)
        i++;
    if (i == n)
        st = sph_fail(err, SPH_EINPUT, "%s: RESTART names PART_%04d, which is neither a file nor a "
                      "snapshot of this file", h5, number);
    else if (io_h5_snapshot(r, i)->n != (size_t)np)
        st = sph_fail(err, SPH_EINPUT, "%s: %zu particles, INDAT says %d", path,
                      io_h5_snapshot(r, i)->n, np);
    else
        st = io_h5_read(r, i, in, NULL, NULL, err);
    io_h5_reader_close(r);
    return st;
}

/* The particles of IPART (number < 0) or, on a restart, of PART_number; a
 * run written with --output hdf5 alone has that snapshot only in PART.h5. */
static enum sph_status load_particles(struct sph_run *run, int number, struct sph_err *err)
{
    char name[48] = "IPART";
    if (number >= 0)
        snprintf(name, sizeof name, "PART_%04d", number);
    char *path = sph_path_join(run->dir, name), *h5 = sph_path_join(run->dir, "PART.h5");
    if (!path || !h5) {
        free(path);
        free(h5);
        return sph_fail(err, SPH_EFAIL, "out of memory");
    }
    struct io_part in = {0};
    enum sph_status st;
    if (number >= 0 && !sph_path_exists(path) && sph_path_exists(h5)) {
        /* messages name the snapshot: "DIR/PART.h5:/snapshot_0003:12: rho: ..." */
        snprintf(name, sizeof name, "PART.h5:/snapshot_%04d", number);
        free(path);
        path = sph_path_join(run->dir, name);
        st = path ? read_h5_snapshot(h5, path, number, run->par.np, &in, err)
                  : sph_fail(err, SPH_EFAIL, "out of memory");
    } else {
        char *text = NULL;
        size_t len = 0;
        st = sph_read_file(path, &text, &len, err);
        /* columns read as REAL(4) in the single-precision build */
        unsigned mask = 0;
#if SPH_SINGLE
        mask = 0x7c | (SPH_POS_DOUBLE ? 0u : 0x3u);
#endif
        if (!st)
            st = io_part_read_dim(text, len, path, SPH_DIM, run->par.np, mask, &in, err);
        free(text);
    }
    free(h5);
    if (!st)
        st = particles_alloc(&run->p, in.n, err);
    if (!st)
        st = particles_alloc_options(run, err);
    struct sph_particles *p = &run->p;
    /* column by column, each freed once copied: the file's values and the
     * particles are not all in memory at once (the load's peak) */
    free(in.col[PART_P]); /* the pressure column is recomputed from the density */
    in.col[PART_P] = NULL;
#define LOAD_COLUMN(c_, field, type)                                                              \
    for (size_t i = 0; !st && i < in.n; i++)                                                      \
        p->field[i] = (type)in.col[c_][i];                                                        \
    free(in.col[c_]);                                                                             \
    in.col[c_] = NULL;
    LOAD_COLUMN(PART_X, x, sph_pos)
    LOAD_COLUMN(PART_Z, z, sph_pos)
    LOAD_COLUMN(PART_U, u, sph_real)
    LOAD_COLUMN(PART_W, w, sph_real)
    SPH_3D(LOAD_COLUMN(PART_Y, y, sph_pos) LOAD_COLUMN(PART_V, v, sph_real))
    LOAD_COLUMN(PART_RHO, rho, sph_real)
    LOAD_COLUMN(PART_M, m, sph_real)
#undef LOAD_COLUMN
    for (size_t i = 0; !st && i < in.n; i++) {
        if (!(p->rho[i] > 0))
            st = sph_fail(err, SPH_EINPUT, "%s:%zu: rho: expected a density > 0, got '%.9g'",
                          path, i + 1, (double)p->rho[i]);
        else if (!(p->m[i] > 0))
            st = sph_fail(err, SPH_EINPUT, "%s:%zu: m: expected a mass > 0, got '%.9g'", path,
                          i + 1, (double)p->m[i]);
        p->te[i] = 0;
        eos_particle(run, i);
        p->flag[i] = 1;
        p->pvol[i] = p->m[i] / p->rho[i];
    }
    io_part_free(&in);
    free(path);
    return st;
}

/* The case's position precision, from the sph_options.h sphgen wrote next
 * to INDAT: 2 = double, 1 = single, 0 = unknown. */
static int case_position_precision(const char *dir)
{
    char *path = sph_path_join(dir, "sph_options.h"), *text = NULL;
    size_t len;
    struct sph_err err;
    int prec = 0;
    if (path && sph_read_file(path, &text, &len, &err) == SPH_OK) {
        if (strstr(text, "#define SPH_PRECISION_XZ SPH_PRECISION_XZ_DOUBLE"))
            prec = 2;
        else if (strstr(text, "#define SPH_PRECISION_XZ SPH_PRECISION_XZ_SINGLE"))
            prec = 1;
        free(text);
    }
    free(path);
    return prec;
}

enum sph_status load_case(struct sph_run *run, const char *dir, struct sph_err *err)
{
    snprintf(run->dir, sizeof run->dir, "%s", dir);
    char *path = sph_path_join(dir, "INDAT"), *text = NULL;
    size_t len = 0;
    if (!path)
        return sph_fail(err, SPH_EFAIL, "out of memory");
    struct sph_indat d;
    int lines[IO_INDAT_NFIELDS_3D];
    enum sph_status st = sph_read_file(path, &text, &len, err);
    if (!st)
        st = io_indat_read_dim(text, len, path, SPH_DIM, &d, lines, err);
    /* kept: a resume snapshot checks that the case is still the same */
    run->indat_text = text;
    run->indat_len = len;
    if (!st) {
        struct indat_ctx x = {path, lines};
        st = check_indat(&x, &d, err);
        if (!st)
            st = capacity_check_memory(run, &d, path, lines[line_of("np")], lines[line_of("h")],
                                       err);
#if SPH_SPECIALISED
        if (!st)
            st = check_specialised(&x, &d, err);
#endif
    }
    free(path);
    if (st)
        return st;
    take_indat(run, &d);
    run->indat = d;
#if SPH_LEGACY_EXACT
    /* the legacy solver was built with the case's position precision */
    int prec = case_position_precision(dir);
    if (prec && prec != (SPH_POS_DOUBLE ? 2 : 1) && !run->quiet)
        fprintf(stderr,
                "sphsolve: warning: the case asks for %s-precision positions but this "
                "legacy-exact build uses %s; the files will not match the legacy byte for "
                "byte (sphsolve-legacy runs the engine the case asks for)\n",
                prec == 2 ? "double" : "single", SPH_POS_DOUBLE ? "double" : "float");
#else
    (void)case_position_precision;
#endif
    char *physics_path = NULL;
    st = load_physics(run, &physics_path, err);
    if (!st) {
        params_derive(run);
        st = diffusion_setup(run, physics_path, err);
    }
    free(physics_path);
    if (st)
        return st;
    run->time = 0;
    run->dt = run->par.dt_initial;
    run->ddt_p = run->ddt_c = run->dt;
    if (run->resume) {
        /* the whole state, grid included, from the snapshot */
        int found;
        SPH_TRY(resume_read(run, &found, err));
        if (found) {
            run->resumed = 1;
            SPH_TRY(load_objects(run, err));
            SPH_TRY(load_walls(run, err));
            SPH_TRY(resume_read_objects(run, err));
            SPH_TRY(capacity_check_disk(run, err));
            SPH_TRY(cells_setup(run, err));
            return mdbc_setup(run, err);
        }
    }

    /* restart: RESTART says where the last run stopped */
    int part = -1; /* the PART_nnnn to continue from; -1: IPART */
    if (run->par.restart >= 1) {
        path = sph_path_join(dir, "RESTART");
        if (!path)
            return sph_fail(err, SPH_EFAIL, "out of memory");
        struct sph_restart r;
        st = sph_read_file(path, &text, &len, err);
        if (st)
            sph_err_prefix(err, "i_restartRun = %d needs the RESTART file of the earlier run",
                           run->par.restart);
        if (!st) {
            st = io_restart_read(text, len, path, &r, err);
            free(text);
        }
        free(path);
        if (st)
            return st;
        run->time = (sph_real)r.time;
        run->dt = (sph_real)r.dt;
        run->ddt_p = run->ddt_c = run->dt;
        if (r.itime > 0) {
            run->itime = r.itime;
            run->ngrab = part = r.ngrab;
        }
    }
    if ((st = load_particles(run, part, err)))
        return st;
    if (SPH_OPT(run, riemann) == RIEMANN_CONSERVATIVE)
        conservative_init(run);
    /* Verlet's step before the first is the loaded state (a leapfrog
     * that starts with an Euler-like half) */
    struct sph_particles *p = &run->p;
    for (size_t i = 0; p->u_prev && i < p->n; i++) {
        p->u_prev[i] = p->u[i];
        SPH_3D(p->v_prev[i] = p->v[i];)
        p->w_prev[i] = p->w[i];
        p->rho_prev[i] = p->rho[i];
        p->te_prev[i] = p->te[i];
    }
    if ((st = load_objects(run, err)) ||
        (st = load_walls(run, err)) || (st = capacity_check_disk(run, err)))
        return st;
    /* after the cell set-up, which orders the boundary particles */
    if ((st = cells_init(run, err)))
        return st;
    return mdbc_setup(run, err);
}

void run_free(struct sph_run *run)
{
    free(run->indat_text);
    run->indat_text = NULL;
    free(run->physics_text);
    run->physics_text = NULL;
    particles_free(&run->p);
    cells_free(&run->cells);
    objects_free(run);
    bodies_free(run);
    normals_free(run);
    mdbc_free(run);
}
