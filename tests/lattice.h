/* A run of fluid particles on a lattice (N x N, spacing 0.05 m, row z = 0
 * first) over a row of NB boundary particles, binned into the solver's
 * cell lists: the test bed of the pair-sum unit tests. `jitter` moves each
 * fluid particle by up to that fraction of the spacing (a fixed sequence). */
#ifndef SPH_TEST_LATTICE_H
#define SPH_TEST_LATTICE_H

#include <math.h>

#include "cells.h"
#include "check.h"
#include "load.h"
#include "particles.h"

enum { N = 30, NB = 20 };
#define LATTICE_DX 0.05

static unsigned lattice_lcg = 12345;
static double lattice_rnd(void)
{
    lattice_lcg = lattice_lcg * 1103515245u + 12345u;
    return (lattice_lcg >> 8) / 16777216.0 - 0.5;
}

static void lattice_setup(struct sph_run *run, int kernel, int kernel_correction, double jitter,
                          struct sph_err *err)
{
    memset(run, 0, sizeof *run);
    const double dx = LATTICE_DX;
    run->opt.kernel = kernel;
    run->opt.kernel_correction = kernel_correction;
    run->opt.eos = EOS_TAIT;
    run->par.np = NB + N * N;
    run->par.nb = run->par.nbf = NB;
    run->par.vorticity = 1;
    run->par.h = (sph_real)(0.92 * sqrt(2.0) * dx);
    run->par.dx0 = run->par.dz0 = (sph_real)dx;
    run->par.lattice = 1;
    run->par.gamma = 7;
    run->par.B = 1;
    run->par.rho0 = 1000;
    params_derive(run);
    run->log = stdout;
    run->quiet = 1;
    CHECK(particles_alloc(&run->p, (size_t)run->par.np, err) == SPH_OK);
    CHECK(particles_alloc_options(run, err) == SPH_OK);
    struct sph_particles *p = &run->p;
    for (int k = 0; k < run->par.np; k++) {
        if (k < NB) {
            p->x[k] = (sph_pos)(k * dx);
            p->z[k] = (sph_pos)(-dx);
        } else {
            p->x[k] = (sph_pos)((((k - NB) % N) + jitter * lattice_rnd()) * dx);
            p->z[k] = (sph_pos)((((k - NB) / N) + jitter * lattice_rnd()) * dx);
        }
        p->rho[k] = (sph_real)(1000 * (1 + 0.01 * jitter * lattice_rnd()));
        p->m[k] = (sph_real)(1000 * dx * dx);
        p->pvol[k] = p->m[k] / p->rho[k];
        p->flag[k] = 1;
    }
    CHECK(cells_init(run, err) == SPH_OK);
    run->xmax_container = 1e30;
    run->xmin_container = -1e30;
    run->zmin_container = -1e30;
    CHECK(cells_refresh(run, err) == SPH_OK);
}

#endif
