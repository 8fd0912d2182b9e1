#include "report.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fileio.h"
#include "objects/objects.h"
#include "options_table.h"
#include "parallel.h"
#include "sph_version.h"

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void clear_bar(struct sph_run *run)
{
    if (run->report.bar_shown) {
        fputs("\r\033[K", run->log);
        run->report.bar_shown = 0;
    }
}

/* the resolved options, grid and build: on stdout and at the head of sph.out */
static void start_text(const struct sph_run *run, const char *dir, FILE *o, int verbose)
{
    const struct sph_params *k = &run->par;
    const struct sph_indat *d = &run->indat;
    fprintf(o, "sphsolve %s (%s): %s\n", SPH_VERSION_STRING, SPH_GIT_REVISION, dir);
    fprintf(o, "  particles  np = %d: %d fixed boundary, %d moving boundary, %d fluid\n", k->np,
            k->nbf, k->nb - k->nbf, k->np - k->nb);
    const struct sph_options *op = &run->opt;
    fprintf(o, "  physics    %s kernel, h = %.6g m; %s; density filter %s",
            sph_option_text(OPTION_AXIS_KERNEL, op->kernel), (double)k->h,
            sph_option_text(OPTION_AXIS_INTEGRATOR, op->integrator),
            op->density_filter == FILTER_MLS ? "MLS"
                                             : sph_option_text(OPTION_AXIS_DENSITY_FILTER,
                                                               op->density_filter));
    if (op->density_filter)
        fprintf(o, " every %d steps", op->filter_period);
    if (op->kernel_correction != KERNEL_CORRECTION_NONE)
        fprintf(o, "; %s kernel correction",
                sph_option_text(OPTION_AXIS_KERNEL_CORRECTION, op->kernel_correction));
    if (k->vorticity == 1)
        fprintf(o, "; vorticity output");
    fprintf(o, ";\n             %s viscosity, %.6g; %s EoS, rho0 = %.6g kg/m^3, "
               "gamma = %.6g, c0 = %.6g m/s;\n             boundaries: %s",
            sph_option_text(OPTION_AXIS_VISCOSITY, op->viscosity), (double)k->viscos_val,
            sph_option_text(OPTION_AXIS_EOS, op->eos), (double)k->rho0, (double)k->gamma,
            (double)k->cs0, sph_option_text(OPTION_AXIS_BOUNDARY, op->boundary));
    if (op->boundary == BOUNDARY_DYNAMIC && op->dbc_period > 1)
        fprintf(o, ", density correction every %d steps", op->dbc_period);
    /* the physics beyond the legacy (PHYSICS), where any is on */
#define REPORT_PHYSICS_NAME(v, NAME, name, value, text, SOLVER)                                   \
    if ((v) == (value) && (value) != 0)                                                           \
        fprintf(o, "; %s", text);
#define REPORT_PHYSICS(AXIS, field, key, what, LIST)                                              \
    {                                                                                             \
        LIST(REPORT_PHYSICS_NAME, op->field)                                                      \
        if (op->field && !strcmp(key, "density_diffusion"))                                       \
            fprintf(o, " density diffusion, delta = %.6g%s", (double)k->dd_delta,                 \
                    k->dd_walls ? " (none within 2h of the walls)" : "");                         \
    }
    SPH_PHYSICS_AXES(REPORT_PHYSICS)
#undef REPORT_PHYSICS
#undef REPORT_PHYSICS_NAME
    for (size_t i = 0; i < run->objects.n; i++)
        fprintf(o, "; %s", objects_kind_words((enum sph_object_kind)run->objects.v[i].kind));
    if (op->periodic_x)
        fprintf(o, "; periodic in x, period %.9g m (x from %.9g to %.9g m)",
                (double)(run->xmax_container - run->xmin_container), (double)run->xmin_container,
                (double)run->xmax_container);
    fputc('\n', o);
    fprintf(o, "  time       dt = %.6g s (%s), tmax = %.6g s, output every %.6g s%s\n",
            (double)run->dt, k->variable_dt ? "variable" : "fixed", (double)k->tmax,
            (double)k->out, run->resumed ? " (resumed)" : run->itime ? " (restart)" : "");
    if (k->variable_dt)
        fprintf(o, "             CFL number %.6g\n", (double)k->cfl);
    fprintf(o, "  build      %s, %s arithmetic, %s, %d thread(s)\n", SPH_DIM_NAME, SPH_REAL_NAME,
            SPH_SPECIALISED    ? "specialised to its sph_options.h"
            : run->physics_len ? "options read from INDAT and PHYSICS"
                               : "options read from INDAT",
            sph_threads());
    fprintf(o, "  output     %s%sDT, ENERGY, RESTART, EPART\n",
            run->out_legacy ? "PART_nnnn, " : "", run->out_hdf5 ? "PART.h5 + PART.xmf, " : "");
#if SPH_DIM == 3
    fprintf(o, "  grid       %d x %d x %d cells of side %.6g m from (%.9g, %.9g, %.9g) m; container "
               "x from %.9g to %.9g m, y from %.9g to %.9g m, z above %.9g m\n",
            run->cells.ncx, run->cells.ncy, run->cells.ncz, (double)(R(1.0) / k->one_over_2h),
            (double)run->cells.xmin, (double)run->cells.ymin, (double)run->cells.zmin,
            (double)run->xmin_container, (double)run->xmax_container,
            (double)run->ymin_container, (double)run->ymax_container,
            (double)run->zmin_container);
#else
    fprintf(o, "  grid       %d x %d cells of side %.6g m from (%.9g, %.9g) m; container x from "
               "%.9g to %.9g m, z above %.9g m\n",
            run->cells.ncx, run->cells.ncz, (double)(R(1.0) / k->one_over_2h),
            (double)run->cells.xmin, (double)run->cells.zmin, (double)run->xmin_container,
            (double)run->xmax_container, (double)run->zmin_container);
#endif
    if (verbose) {
        fprintf(o, "  INDAT:\n");
        for (int i = 0; i < io_indat_nfields(SPH_DIM); i++) {
            const struct io_field *f = &io_indat_fields[i];
            fprintf(o, "    %-20s %-14.9g %s%s%s%s\n", f->key, io_value(f, d), f->desc,
                    f->unit[0] ? " [" : "", f->unit, f->unit[0] ? "]" : "");
        }
    }
    fflush(o);
}

void report_start(struct sph_run *run, const char *dir)
{
    struct sph_report *r = &run->report;
    r->t0 = r->last = wall_now();
    r->first_step = r->last_step = run->itime;
    r->last_time = r->first_time = (double)run->time;
    r->tty = !run->quiet && isatty(fileno(run->log));
    if (!run->quiet)
        start_text(run, dir, run->log, run->verbose);
}

enum sph_status report_log_open(struct sph_run *run, const char *dir, struct sph_err *err)
{
    char *path = sph_path_join(dir, REPORT_LOG_FILE);
    if (!path)
        return sph_fail(err, SPH_EFAIL, "out of memory");
    /* a resumed run adds to the log of the run it continues */
    FILE *f = fopen(path, run->resumed ? "a" : "w");
    if (!f) {
        enum sph_status st = sph_fail(err, SPH_EFAIL, "%s: cannot write: %s", path, strerror(errno));
        free(path);
        return st;
    }
    free(path);
    run->report.file = f;
    if (run->resumed)
        fprintf(f, "\nresumed at step %ld, t = %.9g s, after PART_%04d\n", run->itime,
                (double)run->time, run->ngrab);
    start_text(run, dir, f, 1);
    return SPH_OK;
}

void report_event(struct sph_run *run, const char *fmt, ...)
{
    va_list ap;
    if (!run->quiet) {
        clear_bar(run);
        va_start(ap, fmt);
        vfprintf(run->log, fmt, ap);
        va_end(ap);
    }
    if (run->report.file) {
        va_start(ap, fmt);
        vfprintf(run->report.file, fmt, ap);
        va_end(ap);
        fflush(run->report.file);
    }
}

static void bar(struct sph_run *run, double now)
{
    struct sph_report *r = &run->report;
    const double frac = run->par.tmax > 0 ? (double)run->time / (double)run->par.tmax : 0;
    const double f = frac < 0 ? 0 : frac > 1 ? 1 : frac;
    const double dt_wall = now - r->last;
    const double rate = dt_wall > 0 ? (double)(run->itime - r->last_step) / dt_wall : 0;
    char b[31];
    int full = (int)(f * 30);
    for (int i = 0; i < 30; i++)
        b[i] = i < full ? '#' : '.';
    b[30] = '\0';
    fprintf(run->log, "\r[%s] %5.1f%%  t = %-10.5g of %.5g s  step %-8ld %7.0f steps/s", b,
            100 * f, (double)run->time, (double)run->par.tmax, run->itime, rate);
    const double sim_rate = dt_wall > 0 ? ((double)run->time - r->last_time) / dt_wall : 0;
    if (sim_rate > 0 && f < 1)
        fprintf(run->log, "  ETA %5.0f s ", ((double)run->par.tmax - (double)run->time) / sim_rate);
    else
        fputs("              ", run->log);
    fflush(run->log);
    r->last = now;
    r->last_step = run->itime;
    r->last_time = (double)run->time;
    r->bar_shown = 1;
}

void report_step(struct sph_run *run)
{
    struct sph_report *r = &run->report;
    /* the clock is read every 32 steps, the bar drawn twice a second */
    if (!r->tty || (run->itime & 31))
        return;
    double now = wall_now();
    if (now - r->last >= 0.5)
        bar(run, now);
}

static void output_line(const struct sph_run *run, const char *what, double wall, FILE *o)
{
    fprintf(o, "%-10s t = %-12.7g step %-8ld dt = %-12.6g wall %8.1f s", what, (double)run->time,
            run->itime, (double)run->dt, wall);
    /* the rate of this process: a resumed run's wall clock starts at its snapshot */
    const double t0 = run->report.first_time, span = (double)run->par.tmax - t0;
    if (span > 0 && wall > 0 && (double)run->time > t0) {
        double frac = ((double)run->time - t0) / span;
        if (frac > 0 && frac < 1)
            fprintf(o, "  ETA %.0f s", wall * (1 - frac) / frac);
    }
    fputc('\n', o);
    fflush(o);
}

void report_output(struct sph_run *run, const char *what)
{
    struct sph_report *r = &run->report;
    double wall = wall_now() - r->t0;
    if (r->file)
        output_line(run, what, wall, r->file);
    if (run->quiet || (r->tty && !run->verbose))
        return;
    clear_bar(run);
    output_line(run, what, wall, run->log);
}

static void summary_text(const struct sph_run *run, const char *dir, int failed, double wall,
                         FILE *o, int verbose)
{
    const long steps = run->itime - run->report.first_step;
    if (!failed)
        fprintf(o, "done: %ld steps to t = %.9g s in %.1f s (%.3g particle-steps/s); %ld "
                   "particle(s) left the domain; %d PART outputs, %zu files written in %s\n",
                steps, (double)run->time, wall,
                wall > 0 ? (double)steps * run->par.np / wall : 0.0, run->removed, run->ngrab,
                run->nwritten, dir);
    else
        fprintf(o, "stopped: after %ld steps at t = %.9g s, %.1f s; %zu files written in %s\n",
                steps, (double)run->time, wall, run->nwritten, dir);
    if (verbose)
        for (size_t i = 0; i < run->nwritten; i++)
            fprintf(o, "  %s\n", run->written[i]);
    fflush(o);
}

void report_summary(struct sph_run *run, const char *dir, int failed, const char *why)
{
    clear_bar(run);
    const double wall = wall_now() - run->report.t0;
    if (!run->quiet)
        summary_text(run, dir, failed, wall, run->log, run->verbose);
    FILE *f = run->report.file;
    if (f) {
        if (why)
            fprintf(f, "error: %s\n", why);
        summary_text(run, dir, failed, wall, f, 0);
        if (fclose(f) != 0 && !run->quiet)
            fprintf(stderr, "sphsolve: %s/%s: write error\n", dir, REPORT_LOG_FILE);
        run->report.file = NULL;
    }
}
