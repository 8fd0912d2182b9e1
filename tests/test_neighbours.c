/* The cell-list sweep visits exactly the pairs a brute-force O(N^2) search
 * finds: every boundary-fluid and fluid-fluid pair closer than 2h, each
 * once, and no boundary-boundary pair. Random particles, several h; and
 * x-periodic boxes, where the search is by the nearest image and the sweep
 * must hand each pair the separation to that image. */
#include "cells.h"
#include "check.h"
#include "particles.h"

static unsigned char *seen;
static long visits, duplicates, wrong, bad_dr;
static size_t npart;
static int nbound;
static double period; /* 0: not periodic */

/* x_i - x_j taken to the nearest image */
static double nearest_dx(double dx)
{
    return period > 0 ? dx - period * nearbyint(dx / period) : dx;
}

static void visit(struct sph_run *run, int i, int j, sph_pos drx, sph_pos drz, sph_real rr2)
{
    (void)rr2;
    const double ex = nearest_dx((double)run->p.x[i] - (double)run->p.x[j]);
    const double ez = (double)run->p.z[i] - (double)run->p.z[j];
#pragma omp atomic
    bad_dr += fabs((double)drx - ex) > 1e-9 || fabs((double)drz - ez) > 1e-12;
    /* storage slots back to case indices */
    int ci = run->p.id[i], cj = run->p.id[j];
    int a = ci < cj ? ci : cj, b = ci < cj ? cj : ci;
    unsigned char *s = &seen[(size_t)a * npart + (size_t)b];
    /* the sweep may run on several threads */
#pragma omp atomic
    wrong += b < nbound; /* boundary-boundary */
#pragma omp atomic
    duplicates += *s;
    *s = 1;
#pragma omp atomic
    visits++;
}

#define SWEEP_NAME sweep_record
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2) visit(run, i, j, drx, drz, rr2)
#include "sweep.h"

static unsigned lcg = 2024;
static double rnd(void)
{
    lcg = lcg * 1103515245u + 12345u;
    return (lcg >> 8) / 16777216.0;
}

/* periodic: the boundary is a floor of nb particles at spacing lx / nb from
 * x = 0, the period lx (one spacing past the last), the fluid anywhere in it */
static void one_case(size_t n, int nb, double h, double lx, double lz, int periodic)
{
    static struct sph_run run;
    memset(&run, 0, sizeof run);
    struct sph_err err;
    npart = n;
    nbound = nb;
    run.opt.kernel = KERNEL_WENDLAND;
    run.par.np = (int)n;
    run.par.nb = nb;
    run.par.nbf = nb;
    run.par.h = (sph_real)h;
    run.par.two_h = (sph_real)(2 * h);
    run.par.h2 = (sph_real)(h * h);
    run.par.fourh2 = (sph_real)(4 * h * h);
    run.par.one_over_2h = (sph_real)(1 / (2 * h));
    run.log = stdout;
    run.quiet = 1;
    run.opt.periodic_x = periodic;
    run.par.vnorm_mass = 1;
    run.par.dx0 = (sph_real)(periodic ? lx / nb : 0);
    period = 0;
    CHECK(particles_alloc(&run.p, n, &err) == SPH_OK);
    for (size_t i = 0; i < n; i++) {
        if (periodic) {
            run.p.x[i] = (int)i < nb ? (double)i * lx / nb : rnd() * lx;
            run.p.z[i] = (int)i < nb ? 0 : rnd() * lz;
        } else if ((int)i < nb) { /* boundary particles on the box outline */
            double s = rnd() * 2 * (lx + lz);
            run.p.x[i] = s < lx ? s : s < lx + lz ? lx : s < 2 * lx + lz ? s - lx - lz : 0;
            run.p.z[i] = s < lx ? 0 : s < lx + lz ? s - lx : s < 2 * lx + lz ? lz : s - 2 * lx - lz;
        } else {
            run.p.x[i] = rnd() * lx;
            run.p.z[i] = rnd() * lz;
        }
        run.p.flag[i] = 1;
    }
    CHECK(cells_init(&run, &err) == SPH_OK);
    if (periodic) {
        period = (double)run.xmax_container - (double)run.xmin_container;
        CHECK(fabs(period - lx) < 1e-9);
        run.zmin_container = -1e30;
    } else {
        run.xmax_container = 1e30;
        run.xmin_container = -1e30;
        run.zmin_container = -1e30;
    }
    CHECK(cells_refresh(&run, &err) == SPH_OK);
    seen = calloc(n * n, 1);
    visits = duplicates = wrong = bad_dr = 0;
    sweep_record(&run, NULL);
    long expected = 0, missed = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++) {
            if ((int)j < nb)
                continue;
            const size_t si = (size_t)run.p.slot[i], sj = (size_t)run.p.slot[j];
            sph_pos dx = (sph_pos)nearest_dx(run.p.x[si] - run.p.x[sj]);
            sph_pos dz = run.p.z[si] - run.p.z[sj];
            sph_real rr2 = (sph_real)(dx * dx + dz * dz);
            if (rr2 < run.par.fourh2 && rr2 > R(1e-18)) {
                expected++;
                if (!seen[i * n + j])
                    missed++;
            }
        }
    printf("n=%zu nb=%d h=%g%s: %ld pairs within 2h, %ld visited, %ld missed, %ld twice, %ld "
           "boundary-boundary, %ld with a wrong separation (grid %dx%d)\n",
           n, nb, h, periodic ? " x-periodic" : "", expected, visits, missed, duplicates, wrong,
           bad_dr, run.cells.ncx, run.cells.ncz);
    CHECK(expected > 0);
    CHECK_INT(missed, 0);
    CHECK_INT(duplicates, 0);
    CHECK_INT(wrong, 0);
    CHECK_INT(visits, expected);
    CHECK_INT(bad_dr, 0);
    free(seen);
    cells_free(&run.cells);
    particles_free(&run.p);
}

int main(void)
{
    one_case(800, 100, 0.05, 1.0, 0.6, 0);
    one_case(1500, 0, 0.013, 0.5, 0.5, 0);
    one_case(600, 300, 0.2, 2.0, 0.3, 0);
    one_case(50, 10, 1.0, 1.0, 1.0, 0); /* a single cell */
    one_case(900, 40, 0.05, 1.0, 0.5, 1);
    one_case(400, 25, 0.1, 0.62, 0.8, 1); /* three columns, the last wider */
    one_case(1200, 60, 0.021, 0.9, 0.3, 1);
    return check_summary("test_neighbours");
}
