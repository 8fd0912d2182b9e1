/* sphcompare: compares a run with a reference run (e.g. the legacy Fortran)
 * output by output: particle deviation (max, p99, rms, in units of dx),
 * front position, residual column height, energies and time steps.
 * Thresholds are optional; exit 1 when one is exceeded. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "io_dt.h"
#include "io_energy.h"
#include "io_indat.h"
#include "io_part.h"
#include "sph_version.h"

struct limit {
    int on;
    double value, until; /* threshold, applied to outputs with t <= until */
};

struct opts {
    struct limit max_dev, p99, rms, height, front, energy, dt_time, dt_new;
    double height_x; /* the column is the fluid with x below this */
    int bits, quiet;
};

static void usage(FILE *fp)
{
    fputs("usage: sphcompare [options] REF_DIR RUN_DIR\n"
          "\n"
          "Compares the PART_nnnn files both directories hold, and their ENERGY and DT\n"
          "files. Per output: time, particle deviation |r_run - r_ref| / dx (max, p99,\n"
          "rms, over all particles), front position (max x of the fluid), column height\n"
          "(max z of the fluid with x < 0.1 m), and kinetic/potential energy of the fluid\n"
          "relative to the reference's initial total energy E0.\n"
          "\n"
          "thresholds (each VALUE[:T] applies to outputs with t <= T; default: all):\n"
          "  --max-dev D[:T]    max deviation <= D dx\n"
          "  --p99 D[:T]        99th percentile of the deviation <= D dx\n"
          "  --rms D[:T]        rms deviation <= D dx\n"
          "  --height F[:T]     column height within F (relative) of the reference\n"
          "  --front F[:T]      front position within F (relative)\n"
          "  --energy F[:T]     kinetic and potential energy within F * E0 at every ENERGY row\n"
          "  --dt-time F[:T]    DT time column within F (relative) at every row\n"
          "  --dt-new F[:T]     DT dt_new column within F (relative) at every row\n"
          "other options:\n"
          "  --height-x X       the column is the fluid with x < X (default 0.1 m)\n"
          "  --bits             report the first file, line and column where the runs differ\n"
          "  -q, --quiet        print only the verdict\n"
          "\n"
          "exit status: 0 all thresholds hold, 1 one is exceeded (or --bits: files differ),\n"
          "2 bad input or usage\n",
          fp);
}

static int parse_limit(const char *arg, struct limit *l)
{
    char *end;
    l->value = strtod(arg, &end);
    l->until = INFINITY;
    if (end == arg || !(l->value >= 0))
        return -1;
    if (*end == ':') {
        const char *u = end + 1;
        l->until = strtod(u, &end);
        if (end == u)
            return -1;
    }
    if (*end)
        return -1;
    l->on = 1;
    return 0;
}

static int read_text(const char *dir, const char *name, char **text, size_t *len, char **path)
{
    struct sph_err err;
    *path = sph_path_join(dir, name);
    if (!*path)
        return -1;
    return sph_read_file(*path, text, len, &err) == SPH_OK ? 0 : -1;
}

struct run_files {
    const char *dir;
    struct sph_indat indat;
    struct sph_dt_row *dt;
    size_t ndt;
    struct sph_energy_row *energy;
    size_t nenergy;
};

static enum sph_status load_run(struct run_files *r, struct sph_err *err)
{
    char *text, *path;
    size_t len;
    if (read_text(r->dir, "INDAT", &text, &len, &path)) {
        enum sph_status st = sph_fail(err, SPH_EINPUT, "%s: cannot read", path ? path : r->dir);
        free(path);
        return st;
    }
    enum sph_status st = io_indat_read(text, len, path, &r->indat, err);
    free(text);
    free(path);
    if (st)
        return st;
    if (!read_text(r->dir, "DT", &text, &len, &path)) {
        st = io_dt_read(text, len, path, &r->dt, &r->ndt, err);
        free(text);
    }
    free(path);
    if (st)
        return st;
    if (!read_text(r->dir, "ENERGY", &text, &len, &path)) {
        st = io_energy_read(text, len, path, &r->energy, &r->nenergy, err);
        free(text);
    }
    free(path);
    return st;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

struct stats {
    double max, p99, rms;
    double front[2], height[2];
};

static void fluid_features(const struct io_part *p, int nb, double height_x, double xwall,
                           double *front, double *height)
{
    *front = -INFINITY;
    *height = -INFINITY;
    for (size_t i = (size_t)nb; i < p->n; i++) {
        double x = p->col[PART_X][i], z = p->col[PART_Z][i];
        if (x > xwall) /* a particle parked outside the domain */
            continue;
        if (x > *front)
            *front = x;
        if (x < height_x && z > *height)
            *height = z;
    }
}

static int violates(const struct limit *l, double t, double v)
{
    return l->on && t <= l->until && !(v <= l->value);
}

static int report(const struct opts *o, const char *what, const struct limit *l, double t,
                  const char *where, double v)
{
    if (!violates(l, t, v))
        return 0;
    printf("EXCEEDED: %s at %s (t = %.6g s): %.4g > %.4g\n", what, where, t, v, l->value);
    (void)o;
    return 1;
}

/* --bits: the first byte where two files differ, as line and column */
static int first_difference(const char *a, size_t na, const char *b, size_t nb, int *line,
                            int *col)
{
    size_t n = na < nb ? na : nb;
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < n; i++) {
        if (a[i] != b[i])
            return 1;
        if (a[i] == '\n') {
            (*line)++;
            *col = 1;
        } else {
            (*col)++;
        }
    }
    return na != nb;
}

static int compare_bits(const char *refdir, const char *rundir)
{
    static const char *const fixed[] = {"DT", "ENERGY", "EPART", "RESTART"};
    int differ = 0, compared = 0;
    char name[32];
    for (int k = 0; k < 10000 + 4; k++) {
        const char *nm;
        if (k < 10000) {
            snprintf(name, sizeof name, "PART_%04d", k);
            nm = name;
        } else {
            nm = fixed[k - 10000];
        }
        char *a, *b, *pa, *pb;
        size_t na, nb;
        if (read_text(refdir, nm, &a, &na, &pa)) {
            free(pa);
            continue;
        }
        if (read_text(rundir, nm, &b, &nb, &pb)) {
            free(pa);
            free(pb);
            free(a);
            continue;
        }
        compared++;
        int line, col;
        if (first_difference(a, na, b, nb, &line, &col)) {
            printf("%s: first difference at line %d, column %d\n", nm, line, col);
            differ = 1;
        }
        free(a);
        free(b);
        free(pa);
        free(pb);
        if (differ)
            break;
    }
    if (!differ)
        printf("%d files byte-identical\n", compared);
    return differ;
}

int main(int argc, char **argv)
{
    struct opts o = {.height_x = 0.1};
    const char *dirs[2] = {NULL, NULL};
    int ndir = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        struct limit *l = NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("sphcompare (sphysics-c) %s\n", SPH_VERSION_STRING);
            return 0;
        } else if (!strcmp(a, "--max-dev")) {
            l = &o.max_dev;
        } else if (!strcmp(a, "--p99")) {
            l = &o.p99;
        } else if (!strcmp(a, "--rms")) {
            l = &o.rms;
        } else if (!strcmp(a, "--height")) {
            l = &o.height;
        } else if (!strcmp(a, "--front")) {
            l = &o.front;
        } else if (!strcmp(a, "--energy")) {
            l = &o.energy;
        } else if (!strcmp(a, "--dt-time")) {
            l = &o.dt_time;
        } else if (!strcmp(a, "--dt-new")) {
            l = &o.dt_new;
        } else if (!strcmp(a, "--height-x")) {
            if (++i == argc || (o.height_x = strtod(argv[i], NULL), 0)) {
                fprintf(stderr, "sphcompare: --height-x needs a value\n");
                return 2;
            }
            continue;
        } else if (!strcmp(a, "--bits")) {
            o.bits = 1;
            continue;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o.quiet = 1;
            continue;
        } else if (a[0] == '-') {
            fprintf(stderr, "sphcompare: unknown option '%s' (try --help)\n", a);
            return 2;
        } else {
            if (ndir == 2) {
                fprintf(stderr, "sphcompare: expected two directories\n");
                return 2;
            }
            dirs[ndir++] = a;
            continue;
        }
        if (++i == argc || parse_limit(argv[i], l)) {
            fprintf(stderr, "sphcompare: %s: expected VALUE or VALUE:T, got '%s'\n", a,
                    i < argc ? argv[i] : "nothing");
            return 2;
        }
    }
    if (ndir != 2) {
        usage(stderr);
        return 2;
    }
    if (o.bits)
        return compare_bits(dirs[0], dirs[1]);

    struct sph_err err;
    struct run_files ref = {.dir = dirs[0]}, run = {.dir = dirs[1]};
    if (load_run(&ref, &err) || load_run(&run, &err)) {
        fprintf(stderr, "sphcompare: %s\n", err.msg);
        return 2;
    }
    if (ref.indat.np != run.indat.np || ref.indat.nb != run.indat.nb) {
        fprintf(stderr, "sphcompare: the runs differ in size: np %d / %d, nb %d / %d\n",
                ref.indat.np, run.indat.np, ref.indat.nb, run.indat.nb);
        return 2;
    }
    const double dx = ref.indat.dx > 0 ? ref.indat.dx : 1;
    const int nb = ref.indat.nb;
    double *dev = malloc((size_t)ref.indat.np * sizeof *dev);
    if (!dev)
        return 1;
    int fails = 0, outputs = 0;
    double worst_max = 0, worst_p99 = 0;
    if (!o.quiet)
        printf("%-9s %10s %9s %9s %9s %10s %10s %10s %10s\n", "output", "t", "max/dx", "p99/dx",
               "rms/dx", "front_ref", "front_run", "height_ref", "height_run");
    for (int k = 1; k <= 9999; k++) {
        char name[32], *ta, *tb, *pa, *pb;
        size_t na, nbytes;
        snprintf(name, sizeof name, "PART_%04d", k);
        if (read_text(ref.dir, name, &ta, &na, &pa)) {
            free(pa);
            continue;
        }
        if (read_text(run.dir, name, &tb, &nbytes, &pb)) {
            free(ta);
            free(pa);
            free(pb);
            continue;
        }
        struct io_part a, b;
        if (io_part_read(ta, na, pa, ref.indat.np, 0, &a, &err) ||
            io_part_read(tb, nbytes, pb, ref.indat.np, 0, &b, &err)) {
            fprintf(stderr, "sphcompare: %s\n", err.msg);
            return 2;
        }
        free(ta);
        free(tb);
        free(pa);
        free(pb);
        double t = (size_t)k <= ref.ndt ? ref.dt[k - 1].time : NAN;
        double sum2 = 0;
        for (size_t i = 0; i < a.n; i++) {
            double ddx = a.col[PART_X][i] - b.col[PART_X][i];
            double ddz = a.col[PART_Z][i] - b.col[PART_Z][i];
            dev[i] = sqrt(ddx * ddx + ddz * ddz) / dx;
            sum2 += dev[i] * dev[i];
        }
        qsort(dev, a.n, sizeof *dev, cmp_double);
        struct stats s = {.max = dev[a.n - 1], .p99 = dev[(size_t)floor(0.99 * (double)(a.n - 1))],
                          .rms = sqrt(sum2 / (double)a.n)};
        double xwall = 0;
        for (int i = 0; i < nb; i++)
            if (a.col[PART_X][i] > xwall)
                xwall = a.col[PART_X][i];
        xwall += ref.indat.h > 0 ? ref.indat.h : dx;
        fluid_features(&a, nb, o.height_x, xwall, &s.front[0], &s.height[0]);
        fluid_features(&b, nb, o.height_x, xwall, &s.front[1], &s.height[1]);
        io_part_free(&a);
        io_part_free(&b);
        outputs++;
        if (s.max > worst_max)
            worst_max = s.max;
        if (s.p99 > worst_p99)
            worst_p99 = s.p99;
        if (!o.quiet)
            printf("%-9s %10.6f %9.3g %9.3g %9.3g %10.5f %10.5f %10.5f %10.5f\n", name, t, s.max,
                   s.p99, s.rms, s.front[0], s.front[1], s.height[0], s.height[1]);
        fails += report(&o, "max deviation / dx", &o.max_dev, t, name, s.max);
        fails += report(&o, "p99 deviation / dx", &o.p99, t, name, s.p99);
        fails += report(&o, "rms deviation / dx", &o.rms, t, name, s.rms);
        if (isfinite(s.height[0]))
            fails += report(&o, "column height (relative)", &o.height, t, name,
                            fabs(s.height[1] - s.height[0]) / fabs(s.height[0]));
        if (isfinite(s.front[0]))
            fails += report(&o, "front position (relative)", &o.front, t, name,
                            fabs(s.front[1] - s.front[0]) / fabs(s.front[0]));
    }
    free(dev);
    /* energies, row by row; E0 is the reference's initial fluid energy */
    size_t ne = ref.nenergy < run.nenergy ? ref.nenergy : run.nenergy;
    double worst_e = 0;
    if (ref.nenergy > 0) {
        const double e0 = ref.energy[0].ek_fluid + ref.energy[0].ep_fluid;
        for (size_t r = 0; r < ne; r++) {
            const struct sph_energy_row *a = &ref.energy[r], *b = &run.energy[r];
            double dk = fabs(b->ek_fluid - a->ek_fluid) / fabs(e0);
            double dp = fabs(b->ep_fluid - a->ep_fluid) / fabs(e0);
            double d = dk > dp ? dk : dp;
            if (d > worst_e)
                worst_e = d;
            char where[48];
            snprintf(where, sizeof where, "ENERGY row %zu", r + 1);
            fails += report(&o, "energy difference / E0", &o.energy, a->time, where, d);
        }
        if (ref.nenergy != run.nenergy && !o.quiet)
            printf("note: ENERGY has %zu rows in the reference, %zu in the run\n", ref.nenergy,
                   run.nenergy);
    }
    size_t nd = ref.ndt < run.ndt ? ref.ndt : run.ndt;
    double worst_t = 0, worst_dt = 0;
    for (size_t r = 0; r < nd; r++) {
        const struct sph_dt_row *a = &ref.dt[r], *b = &run.dt[r];
        double dt_ = a->time != 0 ? fabs((double)b->time - a->time) / fabs((double)a->time) : 0;
        double dn = a->dt_new != 0 ? fabs((double)b->dt_new - a->dt_new) / fabs((double)a->dt_new)
                                   : 0;
        if (dt_ > worst_t)
            worst_t = dt_;
        if (dn > worst_dt)
            worst_dt = dn;
        char where[48];
        snprintf(where, sizeof where, "DT row %zu", r + 1);
        fails += report(&o, "DT time (relative)", &o.dt_time, a->time, where, dt_);
        fails += report(&o, "DT dt_new (relative)", &o.dt_new, a->time, where, dn);
    }
    printf("%d outputs compared: worst max %.3g dx, worst p99 %.3g dx; %zu ENERGY rows, worst "
           "%.3g E0; %zu DT rows, worst time %.3g, worst dt_new %.3g (relative)\n",
           outputs, worst_max, worst_p99, ne, worst_e, nd, worst_t, worst_dt);
    printf("%s\n", fails ? "FAIL: thresholds exceeded" : "ok");
    free(ref.dt);
    free(run.dt);
    free(ref.energy);
    free(run.energy);
    return fails ? 1 : outputs == 0 ? 2 : 0;
}
