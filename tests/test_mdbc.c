/* Modified dynamic boundaries (boundary/mdbc.h), 2D build and (the same
 * source with SPH_DIM=3) 3D:
 *  - the ghost nodes of a box container of two staggered layers, as the
 *    legacy generator lays them: a floor particle mirrored across the
 *    interface half a spacing above the floor's top layer, a wall particle
 *    across the wall's, a corner particle across both;
 *  - the interpolation at a ghost node of fluid particles on a perturbed
 *    lattice, with the free surface within the kernel: a linear density
 *    field (so, with the linear Morris equation of state, a linear
 *    pressure field) is extrapolated to the boundary particle exactly
 *    (to rounding), where a Shepard average misses it;
 *  - with no fluid around the ghost, rho0;
 *  - the velocity a boundary particle shows the fluid: a uniform flow
 *    reversed (no-slip) or mirrored across the wall (free-slip).
 * The cell lists are built here by hand (one list per cell of side 2h), so
 * nothing of cells.c is under test. */
#include "boundary/mdbc.h"
#include "check.h"
#include "kernel/kernel.h"
#include "particles.h"

static struct sph_run run;

/* bins the fluid particles [nb, n) into cells of side 2h from (x0, [y0,]
 * z0), the kind-fluid lists of run.cells */
static void bin_fluid(double x0, double y0, double z0, int ncx, int ncy, int ncz)
{
    struct sph_cells *c = &run.cells;
    const struct sph_particles *p = &run.p;
    c->xmin = (sph_real)x0;
    SPH_3D(c->ymin = (sph_real)y0;)
    (void)y0;
    c->zmin = (sph_real)z0;
    c->ncx = ncx;
    c->ncy = ncy;
    c->ncz = ncz;
    c->ncxy = ncx * ncy;
    c->nct = ncx * ncy * ncz;
    c->start[KIND_FLUID] = calloc((size_t)c->nct + 2, sizeof(int));
    c->list[KIND_FLUID] = calloc(p->n + 1, sizeof(int));
    int *cell = calloc(p->n + 1, sizeof(int));
    const double s = 2 * (double)run.par.h;
    for (size_t i = (size_t)run.par.nb; i < p->n; i++) {
        const long ix = (long)floor((p->x[i] - x0) / s), iz = (long)floor((p->z[i] - z0) / s);
        long iy = 0;
        SPH_3D(iy = (long)floor((p->y[i] - y0) / s);)
        CHECK(ix >= 0 && ix < ncx && iy >= 0 && iy < ncy && iz >= 0 && iz < ncz);
        cell[i] = (int)(ix + iy * ncx + iz * ncx * ncy);
        c->start[KIND_FLUID][cell[i] + 1]++;
    }
    for (int k = 0; k < c->nct; k++)
        c->start[KIND_FLUID][k + 1] += c->start[KIND_FLUID][k];
    int *fill = calloc((size_t)c->nct + 1, sizeof(int));
    for (size_t i = (size_t)run.par.nb; i < p->n; i++)
        c->list[KIND_FLUID][c->start[KIND_FLUID][cell[i]] + fill[cell[i]]++] = (int)i;
    free(fill);
    free(cell);
}

/* a deterministic perturbation in [-0.5, 0.5) */
static double jitter(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffff) / 65536.0 - 0.5;
}

int main(void)
{
    printf("%s build\n", SPH_DIM_NAME);
    struct sph_err err;
    struct sph_params *k = &run.par;
    const double dx = 0.02;
    k->h = (sph_real)(1.3 * dx);
    k->h2 = k->h * k->h;
    k->one_over_h = R(1.0) / k->h;
    k->one_over_2h = R(1.0) / (R(2.0) * k->h);
    k->fourh2 = R(4.0) * k->h2;
    k->rho0 = R(1000.0);
    k->dx0 = k->dz0 = (sph_real)dx;
    SPH_3D(k->dy0 = (sph_real)dx;)
    run.opt.kernel = KERNEL_WENDLAND;
    run.opt.mdbc = MDBC_NO_SLIP;
    run.opt.boundary = BOUNDARY_DYNAMIC;
    CHECK(kernel_init(k, KERNEL_WENDLAND, (sph_real)M_PI) == 0);
    snprintf(run.dir, sizeof run.dir, "box");

    /* the box: first the legacy generator's, two layers half a spacing
     * apart (floor at z = 0 and -dx/2, x staggered by dx/2; walls at x = 0,
     * -dx/2 and L, L + dx/2), which mDBC refuses: thinner than the kernel;
     * then three layers on the fluid's lattice behind the interfaces z = 0,
     * x = 0, x = L (and y = 0, y = W in 3D), walls up to 0.3; no fluid yet */
    const double L = 0.4, W = 0.2, top = 0.3;
    const int nx = (int)(L / dx + 0.5), ny = SPH_DIM == 3 ? (int)(W / dx + 0.5) : 0;
    const int nzw = (int)(top / dx + 0.5), nl = 3;
    size_t nb = 0;
    static double bx[40000], by[40000], bz[40000];
#define ADD_B(X, Y, Z) (bx[nb] = (X), by[nb] = (Y), bz[nb] = (Z), nb++)
    for (int layer = 0; layer < 2; layer++) {
        const double o = layer * 0.5 * dx;
        for (int iy = 0; iy <= ny; iy++)
            for (int ix = 0; ix <= nx; ix++)
                ADD_B(ix * dx + o, (SPH_DIM == 3 ? iy * dx + o : 0), -o);
        for (int iz = 1; iz <= nzw; iz++)
            for (int iy = 0; iy <= ny; iy++) {
                ADD_B(-o, (SPH_DIM == 3 ? iy * dx : 0), iz * dx - o);
                ADD_B(L + o, (SPH_DIM == 3 ? iy * dx : 0), iz * dx - o);
            }
        for (int iz = 1; SPH_DIM == 3 && iz <= nzw; iz++)
            for (int ix = 1; ix < nx; ix++) {
                ADD_B(ix * dx, -o, iz * dx - o);
                ADD_B(ix * dx, W + o, iz * dx - o);
            }
    }
    CHECK(particles_alloc(&run.p, nb, &err) == SPH_OK);
    for (size_t i = 0; i < nb; i++) {
        run.p.x[i] = bx[i];
        SPH_3D(run.p.y[i] = by[i];)
        run.p.z[i] = bz[i];
    }
    k->nb = k->nbf = k->np = (int)nb;
    CHECK(mdbc_setup(&run, &err) == SPH_EINPUT);
    printf("legacy boundary: %s\n", err.msg);
    CHECK(strstr(err.msg, "thick") != NULL);
    particles_free(&run.p);

    nb = 0;
    const int jy0 = SPH_DIM == 3 ? -nl : 0, jy1 = SPH_DIM == 3 ? ny + nl : 1;
    for (int l = 0; l < nl; l++) {
        const double o = (l + 0.5) * dx;
        for (int iy = jy0; iy < jy1; iy++)
            for (int ix = -nl; ix < nx + nl; ix++)
                ADD_B((ix + 0.5) * dx, (SPH_DIM == 3 ? (iy + 0.5) * dx : 0), -o);
        for (int iz = 0; iz < nzw; iz++)
            for (int iy = jy0; iy < jy1; iy++) {
                ADD_B(-o, (SPH_DIM == 3 ? (iy + 0.5) * dx : 0), (iz + 0.5) * dx);
                ADD_B(L + o, (SPH_DIM == 3 ? (iy + 0.5) * dx : 0), (iz + 0.5) * dx);
            }
        for (int iz = 0; SPH_DIM == 3 && iz < nzw; iz++)
            for (int ix = 0; ix < nx; ix++) {
                ADD_B((ix + 0.5) * dx, -o, (iz + 0.5) * dx);
                ADD_B((ix + 0.5) * dx, W + o, (iz + 0.5) * dx);
            }
    }
    /* fluid: a perturbed lattice filling the box to H = 0.16, first row and
     * column half a spacing inside */
    const double H = 0.16;
    const int nfx = nx, nfz = (int)(H / dx + 0.5), nfy = SPH_DIM == 3 ? ny : 1;
    const size_t nf = (size_t)nfx * (size_t)nfy * (size_t)nfz;
    CHECK(particles_alloc(&run.p, nb + nf, &err) == SPH_OK);
    struct sph_particles *p = &run.p;
    k->nb = k->nbf = (int)nb;
    k->np = (int)(nb + nf);
    for (size_t i = 0; i < nb; i++) {
        p->x[i] = bx[i];
        SPH_3D(p->y[i] = by[i];)
        p->z[i] = bz[i];
        p->m[i] = 1;
        p->rho[i] = 1000;
    }
    CHECK(mdbc_setup(&run, &err) == SPH_OK);
    /* the interfaces: floor at z = dx/2, wall x = 0 at x = dx/2, wall x = L
     * at L - dx/2 */
    /* a floor particle (z = -dx/2 -> dx/2), a wall particle of the outer
     * layer (x = -2.5 dx -> 2.5 dx) and a corner one (x = L + dx/2 -> L -
     * dx/2, z -> dx/2), in 3D on the plane y = 5.5 dx */
    const struct {
        double x, z, gx, gz;
    } want[3] = {{10.5 * dx, -0.5 * dx, 10.5 * dx, 0.5 * dx},
                 {-2.5 * dx, 5.5 * dx, 2.5 * dx, 5.5 * dx},
                 {L + 0.5 * dx, -0.5 * dx, L - 0.5 * dx, 0.5 * dx}};
    size_t want_floor = 0, want_at[3] = {0, 0, 0};
    for (int q = 0; q < 3; q++) {
        int found = 0;
        for (size_t i = 0; i < nb; i++) {
            if (fabs(bx[i] - want[q].x) > 1e-9 || fabs(bz[i] - want[q].z) > 1e-9 ||
                (SPH_DIM == 3 && fabs(by[i] - 5.5 * dx) > 1e-9))
                continue;
            found++;
            want_at[q] = i;
            if (q == 0)
                want_floor = i;
            printf("ghost of (%g, %g): (%g, %g), want (%g, %g)\n", bx[i], bz[i],
                   (double)run.mdbc.gx[i], (double)run.mdbc.gz[i], want[q].gx, want[q].gz);
            CHECK_NEAR(run.mdbc.gx[i], want[q].gx, 1e-12);
            CHECK_NEAR(run.mdbc.gz[i], want[q].gz, 1e-12);
            SPH_3D(CHECK_NEAR(run.mdbc.gy[i], by[i], 1e-12);)
        }
        CHECK(found == 1);
    }

    /* the linear field rho = 1000 + 3 x - 20 z [+ 5 y], masses rho dx^D */
    unsigned seed = 7;
    size_t i = nb;
    for (int iz = 0; iz < nfz; iz++)
        for (int iy = 0; iy < nfy; iy++)
            for (int ix = 0; ix < nfx; ix++, i++) {
                p->x[i] = (ix + 0.5 + 0.2 * jitter(&seed)) * dx;
                SPH_3D(p->y[i] = (iy + 0.5 + 0.2 * jitter(&seed)) * dx;)
                (void)iy;
                p->z[i] = (iz + 0.5 + 0.2 * jitter(&seed)) * dx;
                p->rho[i] = (sph_real)(1000 + 3 * p->x[i] - 20 * p->z[i] SPH_3D(+5 * p->y[i]));
                p->m[i] = p->rho[i] * (sph_real)pow(dx, SPH_DIM);
            }
    /* one fluid particle exactly on a ghost node (a lattice puts some
     * there): the interpolation must stay exact */
    p->x[nb + 3] = run.mdbc.gx[want_floor];
    SPH_3D(p->y[nb + 3] = run.mdbc.gy[want_floor];)
    p->z[nb + 3] = run.mdbc.gz[want_floor];
    p->rho[nb + 3] = (sph_real)(1000 + 3 * p->x[nb + 3] - 20 * p->z[nb + 3] SPH_3D(+5 * p->y[nb + 3]));
    p->m[nb + 3] = p->rho[nb + 3] * (sph_real)pow(dx, SPH_DIM);
    const double s2h = 2 * (double)k->h;
    bin_fluid(-3 * dx, -3 * dx, -3 * dx, (int)((L + 6 * dx) / s2h) + 1,
              SPH_DIM == 3 ? (int)((W + 6 * dx) / s2h) + 1 : 1, (int)((top + 6 * dx) / s2h) + 1);
    double worst = 0, worst_shepard = 0;
    int first_order = 0, none = 0, fallback = 0;
    for (size_t b = 0; b < nb; b++) {
        const sph_pos g[3] = {run.mdbc.gx[b], SPH_3D(run.mdbc.gy[b]) SPH_2D(0), run.mdbc.gz[b]};
        const sph_pos r[3] = {p->x[b], SPH_3D(p->y[b]) SPH_2D(0), p->z[b]};
        sph_real rho;
        const int how = mdbc_density_at(&run, g, r, &rho);
        const double exact = 1000 + 3 * r[0] - 20 * r[2] + (SPH_DIM == 3 ? 5 * r[1] : 0);
        if (how == 0) {
            none++;
            CHECK_NEAR(rho, 1000, 0);
            continue;
        }
        /* only ghosts with a full fluid neighbourhood below the surface
         * and away from the top of the walls */
        /* (a full neighbourhood must never fall back to Shepard) */
        fallback += how == 1 && g[2] < H - 2 * s2h;
        if (how == 2 && g[2] < H - 2 * s2h) {
            first_order++;
            worst = fmax(worst, fabs((double)rho - exact));
            /* Shepard at the ghost, moved to the boundary particle as the
             * zeroth-order method would: off by the field's change */
            worst_shepard = fmax(worst_shepard, fabs(1000 + 3 * g[0] - 20 * g[2] - exact));
        }
    }
    printf("%d ghosts first order below the surface (%d fell back to Shepard), worst error %.3g "
           "(zeroth order: %.3g); %d with no fluid\n",
           first_order, fallback, worst, worst_shepard, none);
    CHECK(first_order > 50);
    CHECK(fallback == 0);
    CHECK(none > 10); /* the walls above the water */
    CHECK(worst < 1e-7); /* 1e-10 of rho: rounding, through the conditioning */
    CHECK(worst_shepard > 0.1);
    /* near the surface too (the kernel cut by it): still exact */
    double worst_top = 0;
    for (size_t b = 0; b < nb; b++) {
        const sph_pos g[3] = {run.mdbc.gx[b], SPH_3D(run.mdbc.gy[b]) SPH_2D(0), run.mdbc.gz[b]};
        const sph_pos r[3] = {p->x[b], SPH_3D(p->y[b]) SPH_2D(0), p->z[b]};
        sph_real rho;
        if (g[2] > H - 2 * s2h && g[2] < H && mdbc_density_at(&run, g, r, &rho) == 2)
            worst_top = fmax(worst_top, fabs((double)rho - (1000 + 3 * r[0] - 20 * r[2] +
                                                             (SPH_DIM == 3 ? 5 * r[1] : 0))));
    }
    printf("ghosts within 2 kernel radii of the surface: worst error %.3g\n", worst_top);
    CHECK(worst_top < 1e-7);

    /* the velocity the fluid sees: a uniform flow (u, [v,] w) = (0.3, [0.1,]
     * -0.2) past the wall at rest; the ghost's velocity is its Shepard
     * average (exact for a uniform field). No-slip reverses it, free-slip
     * only its components along the normals: the floor particle's w, the
     * wall particle's u, the corner particle's both. */
    const double flow[3] = {0.3, 0.1, -0.2}; /* x, y, z */
    for (size_t j = nb; j < p->n; j++) {
        p->u[j] = (sph_real)flow[0];
        SPH_3D(p->v[j] = (sph_real)flow[1];)
        p->w[j] = (sph_real)flow[2];
    }
    /* per particle of want[]: whether x and z are normals */
    static const int normal[3][2] = {{0, 1}, {1, 0}, {1, 1}};
    for (int slip = 0; slip < 2; slip++) {
        run.opt.mdbc = slip ? MDBC_FREE_SLIP : MDBC_NO_SLIP;
        for (int q = 0; q < 3; q++) {
            sph_real rho, vb[SPH_DIM];
            CHECK(mdbc_state(&run, want_at[q], &rho, vb) == 2);
            const double ux = slip && !normal[q][0] ? flow[0] : -flow[0];
            const double uz = slip && !normal[q][1] ? flow[2] : -flow[2];
            printf("%s: boundary particle (%g, %g) sees (u, w) = (%g, %g), want (%g, %g)\n",
                   slip ? "free-slip" : "no-slip", bx[want_at[q]], bz[want_at[q]], (double)vb[0],
                   (double)vb[SPH_DIM - 1], ux, uz);
            CHECK_NEAR(vb[0], ux, 1e-12);
            CHECK_NEAR(vb[SPH_DIM - 1], uz, 1e-12);
            SPH_3D(CHECK_NEAR(vb[1], slip ? flow[1] : -flow[1], 1e-12);)
            CHECK(rho >= k->rho0);
        }
    }
    mdbc_free(&run);
    particles_free(&run.p);
    free(run.cells.start[KIND_FLUID]);
    free(run.cells.list[KIND_FLUID]);
    return check_summary("test_mdbc");
}
