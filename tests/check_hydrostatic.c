/* check_hydrostatic DIR H [TOL] [--vmax F] [--gap G]: still water in a box
 * with dynamic boundaries, 2D or 3D (the run's INDAT says which), after the
 * run: the fluid has stayed at rest (speeds and displacements small against
 * sqrt(g H) and dx; the largest speed below F sqrt(g H), default 0.05) and
 * the pressure near the bottom is rho0 g (H - z) within TOL (default 5 %;
 * validation/README.md, hydrostatic tank). With --gap (2D): the fluid has
 * not drawn away from the floor and the end walls by more than G spacings:
 * along each, in bins one spacing wide (clear of the corners and the
 * surface), the fluid particle nearest the wall, its distance averaged over
 * the bins, against the same in IPART (the cushion dynamic boundaries
 * leave is about a spacing).
 * IPART already holds that pressure, so the run must also be seen to have
 * advanced: steps in RESTART, DT reaching tmax, particles that moved. */
#include "check.h"
#include "fileio.h"
#include "io_dt.h"
#include "io_indat.h"
#include "io_part.h"
#include "io_restart.h"

static char *read_text(const char *dir, const char *name, size_t *len, char **path)
{
    char *text;
    struct sph_err err;
    *path = sph_path_join(dir, name);
    if (sph_read_file(*path, &text, len, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    return text;
}

static int dim = 2;

static struct io_part read_part(const char *dir, const char *name, long np)
{
    struct io_part p = {0};
    size_t len;
    char *path, *text = read_text(dir, name, &len, &path);
    struct sph_err err;
    if (io_part_read_dim(text, len, path, dim, np, 0, &p, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    free(text);
    free(path);
    return p;
}

/* The run went to tmax: steps were taken, the last DT row (EPART's) is at
 * t >= tmax. */
static void check_advanced(const char *dir, const struct sph_indat *d)
{
    size_t len, n = 0;
    char *path, *text = read_text(dir, "RESTART", &len, &path);
    struct sph_restart r;
    struct sph_dt_row *rows = NULL;
    struct sph_err err;
    if (io_restart_read(text, len, path, &r, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    free(text);
    free(path);
    text = read_text(dir, "DT", &len, &path);
    if (io_dt_read(text, len, path, &rows, &n, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    printf("advanced: %d steps to the last PART (t = %.4g s), %zu DT rows, the last at t = "
           "%.4g s\n",
           r.itime, r.time, n, n ? rows[n - 1].time : 0.0);
    CHECK(r.itime >= 1000);
    CHECK(n >= 2);
    CHECK(n >= 1 && rows[n - 1].time >= d->tmax);
    free(rows);
    free(text);
    free(path);
}

/* The mean over bins of width dx along a wall of the nearest fluid
 * particle's distance to it: side 0 the floor (z = zw), 1 the wall x = xw
 * on the left, 2 on the right; bins from lo to hi along the wall. */
static double wall_distance(const struct io_part *p, size_t nb, int side, double w, double lo,
                            double hi, double dx)
{
    const int nbins = (int)((hi - lo) / dx);
    double sum = 0;
    int used = 0;
    for (int k = 0; k < nbins; k++) {
        double best = INFINITY;
        for (size_t i = nb; i < p->n; i++) {
            const double x = p->col[PART_X][i], z = p->col[PART_Z][i];
            const double along = side == 0 ? x : z;
            if (along < lo + k * dx || along >= lo + (k + 1) * dx)
                continue;
            const double d = side == 0 ? z - w : side == 1 ? x - w : w - x;
            best = fmin(best, d);
        }
        if (isfinite(best)) {
            sum += best;
            used++;
        }
    }
    return used ? sum / used : NAN;
}

/* the largest (over floor and end walls) growth of the fluid's distance
 * to the wall from IPART a to EPART b, in spacings */
static double fluid_wall_gap(const struct io_part *a, const struct io_part *b,
                             const struct sph_indat *d, double H)
{
    const size_t nb = (size_t)d->nb;
    double xl = INFINITY, xr = -INFINITY, zb = INFINITY;
    for (size_t i = 0; i < nb; i++) {
        xl = fmin(xl, a->col[PART_X][i]);
        xr = fmax(xr, a->col[PART_X][i]);
        zb = fmin(zb, a->col[PART_Z][i]);
    }
    /* the walls' inner layers: the boundary particles nearest the fluid */
    double fl = INFINITY, fr = -INFINITY, fb = INFINITY;
    for (size_t i = nb; i < a->n; i++) {
        fl = fmin(fl, a->col[PART_X][i]);
        fr = fmax(fr, a->col[PART_X][i]);
        fb = fmin(fb, a->col[PART_Z][i]);
    }
    double wl = xl, wr = xr, wb = zb;
    for (size_t i = 0; i < nb; i++) {
        const double x = a->col[PART_X][i], z = a->col[PART_Z][i];
        if (x < fl && z > fb + 3 * d->dz)
            wl = fmax(wl, x);
        if (x > fr && z > fb + 3 * d->dz)
            wr = fmin(wr, x);
        if (z < fb && x > fl + 3 * d->dx && x < fr - 3 * d->dx)
            wb = fmax(wb, z);
    }
    const double s = d->dx, m = 3 * s;
    const double g0 = (wall_distance(b, nb, 0, wb, fl + m, fr - m, s) -
                       wall_distance(a, nb, 0, wb, fl + m, fr - m, s)) / d->dz;
    const double g1 = (wall_distance(b, nb, 1, wl, fb + m, H - m, s) -
                       wall_distance(a, nb, 1, wl, fb + m, H - m, s)) / s;
    const double g2 = (wall_distance(b, nb, 2, wr, fb + m, H - m, s) -
                       wall_distance(a, nb, 2, wr, fb + m, H - m, s)) / s;
    printf("fluid-wall gap growth (spacings): floor %.3f, left wall %.3f, right wall %.3f\n", g0,
           g1, g2);
    return fmax(g0, fmax(g1, g2));
}

int main(int argc, char **argv)
{
    double vmax_limit = 0.05, gap_limit = -1;
    int na = 0;
    const char *pos[3] = {NULL, NULL, NULL};
    for (int k = 1; k < argc; k++) {
        if (!strcmp(argv[k], "--vmax") && k + 1 < argc)
            vmax_limit = atof(argv[++k]);
        else if (!strcmp(argv[k], "--gap") && k + 1 < argc)
            gap_limit = atof(argv[++k]);
        else if (na < 3)
            pos[na++] = argv[k];
        else
            na = 4;
    }
    if (na != 2 && na != 3) {
        fprintf(stderr, "usage: check_hydrostatic DIR H [TOL] [--vmax F] [--gap G]\n");
        return 2;
    }
    const char *dir = pos[0];
    const double H = atof(pos[1]), g = 9.81, tol = na == 3 ? atof(pos[2]) : 0.05;
    char *path = sph_path_join(dir, "INDAT"), *text;
    size_t len;
    struct sph_err err;
    struct sph_indat d;
    if (sph_read_file(path, &text, &len, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    dim = io_indat_detect_dim(text, len) == 3 ? 3 : 2;
    if (io_indat_read_dim(text, len, path, dim, &d, NULL, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    printf("%dD tank\n", dim);
    free(text);
    free(path);
    struct io_part a = read_part(dir, "IPART", d.np), b = read_part(dir, "EPART", d.np);
    double vmax = 0, dmax = 0, psum = 0, zsum = 0, v2 = 0, d2 = 0;
    int nbottom = 0, nf = 0;
    for (size_t i = (size_t)d.nb; i < b.n; i++) {
        double u = b.col[PART_U][i], w = b.col[PART_W][i];
        double vy = dim == 3 ? b.col[PART_V][i] : 0;
        double v = sqrt(u * u + vy * vy + w * w);
        double dx_ = b.col[PART_X][i] - a.col[PART_X][i], dz_ = b.col[PART_Z][i] - a.col[PART_Z][i];
        double dy_ = dim == 3 ? b.col[PART_Y][i] - a.col[PART_Y][i] : 0;
        double disp = sqrt(dx_ * dx_ + dy_ * dy_ + dz_ * dz_) / d.dx;
        v2 += v * v;
        d2 += disp * disp;
        nf++;
        if (v > vmax)
            vmax = v;
        if (disp > dmax)
            dmax = disp;
        if (b.col[PART_Z][i] < 2 * d.dz) {
            psum += b.col[PART_P][i];
            zsum += b.col[PART_Z][i];
            nbottom++;
        }
    }
    const double c = sqrt(g * H);
    CHECK(nbottom > 10);
    double zb = zsum / nbottom, pb = psum / nbottom, pwant = d.rho0 * g * (H - zb);
    const double vrms = sqrt(v2 / nf), drms = sqrt(d2 / nf);
    printf("speed: max %.4g m/s (%.3g sqrt(gH)), rms %.3g sqrt(gH); displacement: max %.3g dx, "
           "rms %.3g dx\n",
           vmax, vmax / c, vrms / c, dmax, drms);
    printf("bottom layer (%d particles, mean z = %.4g m): p = %.1f Pa, rho0 g (H - z) = %.1f Pa, "
           "ratio %.4f\n",
           nbottom, zb, pb, pwant, pb / pwant);
    CHECK(vmax < vmax_limit * c);
    CHECK(vrms < 0.01 * c);
    CHECK(drms < 0.5);
    /* ... but not frozen: a solver that never moves a particle fails here */
    CHECK(dmax > 1e-3);
    check_advanced(dir, &d);
    CHECK_NEAR(pb / pwant, 1.0, tol);
    if (gap_limit >= 0) {
        CHECK(dim == 2);
        const double gap = fluid_wall_gap(&a, &b, &d, H);
        CHECK(gap <= gap_limit);
    }
    io_part_free(&a);
    io_part_free(&b);
    return check_summary("check_hydrostatic");
}
