/* The cell-list sweep visits exactly the pairs a brute-force O(N^2) search
 * finds: every boundary-fluid and fluid-fluid pair closer than 2h, each
 * once, and no boundary-boundary pair. Random particles, several h. */
#include "cells.h"
#include "check.h"
#include "particles.h"

static unsigned char *seen;
static long visits, duplicates, wrong;
static size_t npart;
static int nbound;

static void visit(struct sph_run *run, int i, int j, sph_real rr2)
{
    (void)run;
    (void)rr2;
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
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2) visit(run, i, j, rr2)
#include "sweep.h"

static unsigned lcg = 2024;
static double rnd(void)
{
    lcg = lcg * 1103515245u + 12345u;
    return (lcg >> 8) / 16777216.0;
}

static void one_case(size_t n, int nb, double h, double lx, double lz)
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
    run.log = stdout;
    run.quiet = 1;
    CHECK(particles_alloc(&run.p, n, &err) == SPH_OK);
    for (size_t i = 0; i < n; i++) {
        if ((int)i < nb) { /* boundary particles on the box outline */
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
    run.xmax_container = 1e30;
    run.xmin_container = -1e30;
    run.zmin_container = -1e30;
    CHECK(cells_refresh(&run, &err) == SPH_OK);
    seen = calloc(n * n, 1);
    visits = duplicates = wrong = 0;
    sweep_record(&run, NULL);
    long expected = 0, missed = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++) {
            if ((int)j < nb)
                continue;
            const size_t si = (size_t)run.p.slot[i], sj = (size_t)run.p.slot[j];
            sph_pos dx = run.p.x[si] - run.p.x[sj], dz = run.p.z[si] - run.p.z[sj];
            sph_real rr2 = (sph_real)(dx * dx + dz * dz);
            if (rr2 < run.par.fourh2 && rr2 > R(1e-18)) {
                expected++;
                if (!seen[i * n + j])
                    missed++;
            }
        }
    printf("n=%zu nb=%d h=%g: %ld pairs within 2h, %ld visited, %ld missed, %ld twice, %ld "
           "boundary-boundary (grid %dx%d)\n",
           n, nb, h, expected, visits, missed, duplicates, wrong, run.cells.ncx, run.cells.ncz);
    CHECK(expected > 0);
    CHECK_INT(missed, 0);
    CHECK_INT(duplicates, 0);
    CHECK_INT(wrong, 0);
    CHECK_INT(visits, expected);
    free(seen);
    cells_free(&run.cells);
    particles_free(&run.p);
}

int main(void)
{
    one_case(800, 100, 0.05, 1.0, 0.6);
    one_case(1500, 0, 0.013, 0.5, 0.5);
    one_case(600, 300, 0.2, 2.0, 0.3);
    one_case(50, 10, 1.0, 1.0, 1.0); /* a single cell */
    return check_summary("test_neighbours");
}
