/* Density diffusion (diffusion/density_diffusion.h), 2D build and (the same
 * source with SPH_DIM=3) 3D:
 *  - a pair by hand: Molteni & Colagrossi's D_i = delta h c0 2 (rho_i -
 *    rho_j) f m_j/rho_j for grad W = f r_ij, with f, r and the densities
 *    chosen so the numbers are round; nothing for a pair with a boundary
 *    particle;
 *  - the hydrostatic correction's series against pow(), over the range
 *    the set-up allows, and the set-up refusing a case outside it;
 *  - a still column at Tait hydrostatic density: the sum over the
 *    neighbours (brute force, cubic kernel) of a particle next to the free
 *    surface of Molteni's term pulls the densities together (it is of the
 *    size of the hydrostatic gradient),
 *    Fourtakas's is left with the second-order remainder only, below
 *    rho0 g 2h / B of Molteni's;
 *  - delta-SPH (Antuono et al. 2010): on a linear density field sampled on
 *    a perturbed lattice with free surfaces, the renormalised gradients are
 *    exact and the term vanishes to rounding; Molteni's does not;
 *  - beside dynamic boundaries (par.dd_walls): a pair gives nothing to the
 *    side next to a wall (DDI 0), and diffusion_inner marks exactly the
 *    fluid particles with a boundary particle closer than 2h (against a
 *    brute-force search, with walls and particles of an obstacle strewn
 *    over the fluid; the boundary's cell lists built here by hand). */
#include "boundary/pair_dynamic.h"
#include "check.h"
#include "diffusion/density_diffusion.h"
#include "diffusion/density_gradient.h"
#include "kernel/kernel.h"
#include "particles.h"

static struct sph_run run;
/* the pair's DDI_I, DDI_J inputs (read where par.dd_walls) */
static sph_real pair_ddi[2] = {R(1.0), R(1.0)};

/* the term of one pair with grad_i W = f r_ij and (delta-SPH) the sum of
 * the two renormalised gradients gs (x, y, z); D_i and D_j */
static void pair_term_g(sph_real f, const double dr[3], double rho_i, double rho_j, double mi,
                        double mj, sph_real fluid, const double gs[3], double *di, double *dj)
{
    sph_real in[PAIR_INPUTS] = {0}, ti[PAIR_TERMS] = {0}, tj[PAIR_TERMS] = {0};
    in[IN_DGX_SUM] = (sph_real)gs[0];
    SPH_3D(in[IN_DGY_SUM] = (sph_real)gs[1];)
    in[IN_DGZ_SUM] = (sph_real)gs[2];
    in[IN_RHO_SUM] = (sph_real)(rho_i + rho_j);
    in[IN_DRHO] = (sph_real)(rho_i - rho_j);
    in[IN_MI] = (sph_real)mi;
    in[IN_MJ] = (sph_real)mj;
    in[IN_DDI_I] = pair_ddi[0];
    in[IN_DDI_J] = pair_ddi[1];
    const sph_pos drx = dr[0], drz = dr[2];
    SPH_3D(const sph_pos dry = dr[1];)
    const sph_real rr2 = (sph_real)(drx * drx SPH_3D(+dry * dry) + drz * drz);
    const sph_real fx = f * (sph_real)drx, fz = f * (sph_real)drz;
    SPH_3D(const sph_real fy = f * (sph_real)dry;)
    const struct pair_geom g = {drx, SPH_3D(dry, ) drz, rr2, 0,  fx,
                                SPH_3D(fy, ) fz,  fx,   SPH_3D(fy, ) fz};
    struct pair_io io = {in, ti, tj, 1, 1, 0, fluid};
    density_diffusion_term(&run.par, &g, &io);
    *di = (double)ti[TERM_RHO_D];
    *dj = (double)tj[TERM_RHO_D];
}

static void pair_term(sph_real f, const double dr[3], double rho_i, double rho_j, double mi,
                      double mj, sph_real fluid, double *di, double *dj)
{
    static const double zero[3] = {0, 0, 0};
    pair_term_g(f, dr, rho_i, rho_j, mi, mj, fluid, zero, di, dj);
}

static enum sph_status setup(int member, double coef_B)
{
    struct sph_err err;
    run.opt.density_diffusion = member;
    run.opt.eos = EOS_TAIT;
    run.par.B = (sph_real)coef_B;
    run.par.cs0 = r_sqrt(run.par.gamma * run.par.B / run.par.rho0);
    const enum sph_status st = diffusion_setup(&run, "PHYSICS", &err);
    if (st)
        printf("set-up: %s\n", err.msg);
    return st;
}

/* a deterministic perturbation in [-0.5, 0.5) */
static double jitter(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffff) / 65536.0 - 0.5;
}

/* delta-SPH against Molteni on the linear field rho = 1000 + 30 x [+ 20 y]
 * - 50 z sampled on a lattice perturbed by up to 0.15 dx, a block of fluid
 * with free surfaces on every side (no boundary): the renormalised
 * gradients (density_gradient.h) are the field's own to rounding at every
 * particle, and delta-SPH's term summed over each particle's neighbours
 * vanishes to rounding, at the surface too, where Molteni's does not */
static void linear_field(void)
{
    struct sph_params *k = &run.par;
    struct sph_err err;
    const double dx = 0.01, grad[3] = {30, 20, -50};
    const int nx = 10, ny = SPH_DIM == 3 ? 8 : 1, nz = 9;
    const size_t n = (size_t)nx * (size_t)ny * (size_t)nz;
    struct sph_particles *p = &run.p;
    CHECK(particles_alloc(p, n, &err) == SPH_OK);
    sph_real **a[] = {&p->dsph_xx, &p->dsph_xz, &p->dsph_zz, &p->dsph_gx, &p->dsph_gz,
                      SPH_3D(&p->dsph_xy, &p->dsph_yy, &p->dsph_yz, &p->dsph_gy, )};
    for (size_t q = 0; q < sizeof a / sizeof a[0]; q++)
        CHECK((*a[q] = calloc(n, sizeof(sph_real))) != NULL);
    unsigned seed = 11;
    size_t i = 0;
    for (int iz = 0; iz < nz; iz++)
        for (int iy = 0; iy < ny; iy++)
            for (int ix = 0; ix < nx; ix++, i++) {
                p->x[i] = (ix + 0.3 * jitter(&seed)) * dx;
                SPH_3D(p->y[i] = (iy + 0.3 * jitter(&seed)) * dx;)
                p->z[i] = (iz + 0.3 * jitter(&seed)) * dx;
                double y = 0;
                SPH_3D(y = (double)p->y[i];)
                (void)iy;
                p->rho[i] = (sph_real)(1000 + grad[0] * p->x[i] + grad[1] * y + grad[2] * p->z[i]);
                p->m[i] = p->rho[i] * (sph_real)pow(dx, SPH_DIM);
                p->pvol[i] = p->m[i] / p->rho[i];
            }
    k->h = (sph_real)(1.3 * dx);
    k->h2 = k->h * k->h;
    k->one_over_h = R(1.0) / k->h;
    k->fourh2 = R(4.0) * k->h2;
    CHECK(kernel_init(k, KERNEL_WENDLAND, (sph_real)M_PI) == 0);
    /* d = r_i - r_j, f = grad_i W over every pair within the support */
#define PAIRS_BEGIN                                                                               \
    for (size_t pi = 0; pi < n; pi++)                                                             \
        for (size_t pj = pi + 1; pj < n; pj++) {                                                  \
            const double d[3] = {(double)(p->x[pi] - p->x[pj]),                                   \
                                 SPH_DIM == 3 ? (double)(SPH_3D(p->y[pi] - p->y[pj]) SPH_2D(0)) : 0, \
                                 (double)(p->z[pi] - p->z[pj])};                                  \
            const double rr2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];                           \
            if (!(rr2 < (double)k->fourh2))                                                       \
                continue;                                                                         \
            sph_real w, f;                                                                        \
            kernel_eval(k, KERNEL_WENDLAND, (sph_real)rr2, &w, &f);
#define PAIRS_END }
    PAIRS_BEGIN
    dsph_pair(p, (int)pi, (int)pj, (sph_real)d[0], SPH_3D((sph_real)d[1],) (sph_real)d[2],
              f * (sph_real)d[0], SPH_3D(f * (sph_real)d[1],) f * (sph_real)d[2]);
    PAIRS_END
    double gerr = 0;
    int singular = 0;
    for (size_t q = 0; q < n; q++) {
        dsph_finish(p, q);
        const double g[3] = {(double)p->dsph_gx[q], SPH_DIM == 3 ? (double)SPH_3D(p->dsph_gy[q]) SPH_2D(0) : 0,
                             (double)p->dsph_gz[q]};
        if (g[0] == 0 && g[1] == 0 && g[2] == 0) {
            singular++;
            continue;
        }
        for (int c = 0; c < 3; c++)
            gerr = fmax(gerr, fabs(g[c] - (SPH_DIM == 2 && c == 1 ? 0 : grad[c])));
    }
    printf("delta-SPH: renormalised gradients of %zu particles (%d near singular): worst error "
           "%.3g of |grad rho| ~ 60\n",
           n, singular, gerr);
    CHECK(singular == 0);
    CHECK(gerr < (SPH_SINGLE ? 1e-2 : 1e-9));
    double sum_d[2][1024] = {{0}};
    CHECK(n <= 1024);
    for (int member = 0; member < 2; member++) {
        CHECK(setup(member ? DENSITY_DIFFUSION_ANTUONO : DENSITY_DIFFUSION_MOLTENI,
                    400.0 * 1000.0 / 7.0) == SPH_OK);
        CHECK(k->dd_dsph == member);
        PAIRS_BEGIN
        const double gs[3] = {(double)(p->dsph_gx[pi] + p->dsph_gx[pj]),
                              SPH_DIM == 3 ? (double)SPH_3D(p->dsph_gy[pi] + p->dsph_gy[pj]) SPH_2D(0) : 0,
                              (double)(p->dsph_gz[pi] + p->dsph_gz[pj])};
        double di, dj;
        pair_term_g(f, d, (double)p->rho[pi], (double)p->rho[pj], (double)p->m[pi],
                    (double)p->m[pj], R(1.0), gs, &di, &dj);
        sum_d[member][pi] += di;
        sum_d[member][pj] += dj;
        PAIRS_END
    }
#undef PAIRS_BEGIN
#undef PAIRS_END
    /* at the free surface (the top two rows) and everywhere */
    double worst[2][2] = {{0, 0}, {0, 0}}; /* [member][surface] */
    for (size_t q = 0; q < n; q++) {
        const int top = p->z[q] > (nz - 2.5) * dx;
        for (int member = 0; member < 2; member++)
            worst[member][top] = fmax(worst[member][top], fabs(sum_d[member][q]));
    }
    printf("delta-SPH: largest |sum D_i|: Molteni %.3g (surface %.3g), delta-SPH %.3g (surface "
           "%.3g) kg/m^3/s\n",
           worst[0][0], worst[0][1], worst[1][0], worst[1][1]);
    CHECK(worst[0][1] > 1.0); /* Molteni: delta h c0 |grad rho| / h, about 10 */
    CHECK(fmax(worst[1][0], worst[1][1]) < (SPH_SINGLE ? 1e-2 : 1e-9) * worst[0][1]);
    for (size_t q = 0; q < sizeof a / sizeof a[0]; q++) {
        free(*a[q]);
        *a[q] = NULL;
    }
    particles_free(p);
}

/* diffusion_inner against brute force: a floor (z = 0) and a wall (x = 0)
 * of two staggered boundary layers and a few boundary particles inside a
 * block of fluid on a perturbed lattice beside them */
static void inner_flags(void)
{
    struct sph_err err;
    struct sph_params *k = &run.par;
    struct sph_particles *p = &run.p;
    struct sph_cells *c = &run.cells;
    const double dx = 0.01;
    k->h = (sph_real)(1.3 * dx);
    k->h2 = k->h * k->h;
    k->fourh2 = R(4.0) * k->h2;
    k->one_over_2h = R(0.5) / k->h;
    const int nxb = 40, ny = SPH_DIM == 3 ? 6 : 1, nzf = 20, nxf = 30;
    /* the boundary: a floor of 2 nxb, a wall of 2 nzf, ny deep; the fluid */
    /* and an obstacle: nobs boundary particles strewn over the fluid, so
     * that the search must look into the cells on every side */
    const int nobs = 12;
    const size_t nb = (size_t)(2 * nxb + 2 * nzf) * (size_t)ny + (size_t)nobs;
    const size_t n = nb + (size_t)nxf * (size_t)nzf * (size_t)ny;
    CHECK(particles_alloc(p, n, &err) == SPH_OK);
    CHECK((p->dd_inner = calloc(n, sizeof(sph_real))) != NULL);
    k->nb = (int)nb;
    size_t i = 0;
    unsigned seed = 5;
    for (int iy = 0; iy < ny; iy++)
        for (int l = 0; l < 2; l++) {
            for (int ix = 0; ix < nxb; ix++, i++) { /* the floor, z = 0 and -dx/2 */
                p->x[i] = (ix + 0.5 * l) * dx;
                SPH_3D(p->y[i] = iy * dx;)
                p->z[i] = -0.5 * l * dx;
            }
            for (int iz = 0; iz < nzf; iz++, i++) { /* the wall, x = 0 and -dx/2 */
                p->x[i] = -0.5 * l * dx;
                SPH_3D(p->y[i] = iy * dx;)
                p->z[i] = (iz + 1 + 0.5 * l) * dx;
            }
        }
    for (int o = 0; o < nobs; o++, i++) {
        p->x[i] = (5 + (nxf - 10) * (jitter(&seed) + 0.5)) * dx;
        SPH_3D(p->y[i] = (ny - 1) * (jitter(&seed) + 0.5) * dx;)
        p->z[i] = (5 + (nzf - 10) * (jitter(&seed) + 0.5)) * dx;
    }
    CHECK(i == nb);
    for (int iy = 0; iy < ny; iy++)
        for (int iz = 0; iz < nzf; iz++)
            for (int ix = 0; ix < nxf; ix++, i++) {
                p->x[i] = (ix + 1 + 0.3 * jitter(&seed)) * dx;
                SPH_3D(p->y[i] = (iy + 0.3 * jitter(&seed)) * dx;)
                p->z[i] = (iz + 1 + 0.3 * jitter(&seed)) * dx;
            }
    CHECK(i == n);
    /* the boundary's cells of side 2h from (-2h, [-2h,] -2h) */
    const double s2h = 2 * (double)k->h, x0 = -s2h, y0 = -s2h, z0 = -s2h;
    c->xmin = (sph_real)x0;
    SPH_3D(c->ymin = (sph_real)y0;)
    (void)y0;
    c->zmin = (sph_real)z0;
    c->ncx = 30;
    c->ncy = SPH_DIM == 3 ? 6 : 1;
    c->ncz = 20;
    c->ncxy = c->ncx * c->ncy;
    c->nct = c->ncxy * c->ncz;
    c->start[KIND_BOUNDARY] = calloc((size_t)c->nct + 2, sizeof(int));
    c->list[KIND_BOUNDARY] = calloc(nb + 1, sizeof(int));
    int *cell = calloc(nb + 1, sizeof(int)), *fill = calloc((size_t)c->nct + 1, sizeof(int));
    CHECK(c->start[KIND_BOUNDARY] && c->list[KIND_BOUNDARY] && cell && fill);
    for (size_t b = 0; b < nb; b++) {
        const long ix = (long)floor((p->x[b] - x0) / s2h), iz = (long)floor((p->z[b] - z0) / s2h);
        long iy = 0;
        SPH_3D(iy = (long)floor((p->y[b] - y0) / s2h);)
        CHECK(ix >= 0 && ix < c->ncx && iy >= 0 && iy < c->ncy && iz >= 0 && iz < c->ncz);
        cell[b] = (int)(ix + iy * c->ncx + iz * c->ncxy);
        c->start[KIND_BOUNDARY][cell[b] + 1]++;
    }
    for (int q = 0; q < c->nct; q++)
        c->start[KIND_BOUNDARY][q + 1] += c->start[KIND_BOUNDARY][q];
    for (size_t b = 0; b < nb; b++)
        c->list[KIND_BOUNDARY][c->start[KIND_BOUNDARY][cell[b]] + fill[cell[b]]++] = (int)b;
    free(fill);
    free(cell);
    for (size_t q = 0; q < n; q++)
        p->dd_inner[q] = R(0.5); /* each must be written */
    diffusion_inner(&run);
    int wrong = 0, near = 0;
    for (size_t q = 0; q < n; q++) {
        int close = 0;
        for (size_t b = 0; q >= nb && b < nb && !close; b++) {
            const double d[3] = {(double)(p->x[q] - p->x[b]),
                                 SPH_DIM == 3 ? (double)(SPH_3D(p->y[q] - p->y[b]) SPH_2D(0)) : 0,
                                 (double)(p->z[q] - p->z[b])};
            close = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < (double)k->fourh2;
        }
        const sph_real want = q < nb || close ? R(0.0) : R(1.0);
        near += q >= nb && close;
        wrong += p->dd_inner[q] != want;
    }
    printf("beside the walls: %d of %zu fluid particles within 2h of a boundary particle; %d "
           "flags wrong\n",
           near, n - nb, wrong);
    CHECK(wrong == 0);
    CHECK(near > 0 && near < (int)(n - nb) / 2);
    free(c->start[KIND_BOUNDARY]);
    free(c->list[KIND_BOUNDARY]);
    c->start[KIND_BOUNDARY] = NULL;
    c->list[KIND_BOUNDARY] = NULL;
    free(p->dd_inner);
    p->dd_inner = NULL;
    particles_free(p);
}

int main(void)
{
    printf("%s build\n", SPH_DIM_NAME);
    struct sph_params *k = &run.par;
    k->h = R(0.1);
    k->rho0 = R(1000.0);
    k->gamma = R(7.0);
    k->g = R(9.81);
    k->dd_delta = R(0.1);
    /* c0 = 10 m/s: B = c0^2 rho0 / gamma */
    CHECK(setup(DENSITY_DIFFUSION_MOLTENI, 100.0 * 1000.0 / 7.0) == SPH_OK);
    CHECK_NEAR(k->cs0, 10.0, 1e-12);
    CHECK_NEAR(k->dd_coef, 8 * 0.1 * 0.1 * 10, 1e-12);
    CHECK_NEAR(k->dd_a, 0, 0); /* Molteni: no hydrostatic part */

    /* the pair by hand: delta h c0 = 0.1, f = -5, rho_i = 1000, rho_j = 1010,
     * m = 1: D_i = 0.1 x 2 x (-10) x (-5) / 1010 = 0.00990099..,
     * D_j = 0.1 x 2 x 10 x (-5) / 1000 = -0.01: the lighter gains */
    const double dr[3] = {0.06, SPH_DIM == 3 ? 0.02 : 0, 0.08};
    double di, dj;
    pair_term(R(-5.0), dr, 1000, 1010, 1, 1, R(1.0), &di, &dj);
    printf("Molteni pair: D_i = %.12g, D_j = %.12g\n", di, dj);
    CHECK_NEAR(di, 10.0 / 1010.0, 1e-13);
    CHECK_NEAR(dj, -0.01, 1e-13);
    /* the same with a boundary particle: nothing */
    pair_term(R(-5.0), dr, 1000, 1010, 1, 1, R(0.0), &di, &dj);
    CHECK(di == 0 && dj == 0);
    /* beside dynamic boundaries: nothing for the side next to a wall */
    k->dd_walls = 1;
    pair_ddi[0] = R(0.0);
    pair_term(R(-5.0), dr, 1000, 1010, 1, 1, R(1.0), &di, &dj);
    CHECK(di == 0);
    CHECK_NEAR(dj, -0.01, 1e-13);
    pair_ddi[0] = R(1.0);
    pair_ddi[1] = R(0.0);
    pair_term(R(-5.0), dr, 1000, 1010, 1, 1, R(1.0), &di, &dj);
    CHECK_NEAR(di, 10.0 / 1010.0, 1e-13);
    CHECK(dj == 0);
    pair_ddi[1] = R(1.0);
    k->dd_walls = 0;

    /* the series against pow over the range the set-up allows: with
     * h = 0.1, x = rho0 g 2h / B = 2h gamma g / c0^2 is 0.55 for c0 = 5 m/s
     * (refused) and 0.095 for c0 = 12 m/s, about the limit */
    CHECK(setup(DENSITY_DIFFUSION_FOURTAKAS, 25.0 * 1000.0 / 7.0) == SPH_EINPUT);
    CHECK(setup(DENSITY_DIFFUSION_FOURTAKAS, 144.0 * 1000.0 / 7.0) == SPH_OK);
    CHECK_NEAR(k->dd_a, 1000.0 * 9.81 / (144.0 * 1000.0 / 7.0), 1e-12);
    double worst = 0;
    const double xmax = (double)k->dd_a * 2 * (double)k->h;
    for (int q = -1000; q <= 1000; q++) {
        const double x = xmax * q / 1000.0;
        sph_real hp, hm;
        diffusion_hydrostatic(k, (sph_real)x, &hp, &hm);
        /* (expm1 and log1p: pow(1 + x) - 1 loses digits for small x) */
        const double ep = expm1(log1p(x) / 7.0), em = expm1(log1p(-x) / 7.0);
        const double e = fmax(fabs((double)hp - ep), fabs((double)hm - em)) / (fabs(x) / 7 + 1e-300);
        if (q && e > worst)
            worst = e;
    }
    printf("series: x up to %.4g, worst error %.3g of x/gamma\n", xmax, worst);
    CHECK(worst < (SPH_SINGLE ? 1e-6 : 1e-14));

    /* a still column of Tait hydrostatic density, a particle row at the
     * free surface z = H; the terms summed over the neighbours of a
     * particle one row below it (deep inside, a lattice's symmetry cancels
     * the first-order part of either term; near the surface the kernel is
     * cut and it does not) */
    CHECK(setup(DENSITY_DIFFUSION_MOLTENI, 400.0 * 1000.0 / 7.0) == SPH_OK); /* c0 = 20 */
    const double dx = 0.01, H = 0.3;
    k->h = (sph_real)(1.3 * dx);
    k->h2 = k->h * k->h;
    k->one_over_h = R(1.0) / k->h;
    k->fourh2 = R(4.0) * k->h2;
    CHECK(kernel_init(k, KERNEL_CUBIC, (sph_real)M_PI) == 0);
    const double mass = 1000.0 * pow(dx, SPH_DIM);
    double sum[3] = {0, 0, 0}; /* none, Molteni, Fourtakas */
    for (int member = DENSITY_DIFFUSION_MOLTENI; member <= DENSITY_DIFFUSION_FOURTAKAS; member++) {
        CHECK(setup(member, 400.0 * 1000.0 / 7.0) == SPH_OK);
        const double zi = H - dx, a = 1000.0 * 9.81 / (double)k->B;
        const double rho_i = 1000.0 * pow(1 + a * (H - zi), 1 / 7.0);
        for (int ix = -3; ix <= 3; ix++)
            for (int iy = (SPH_DIM == 3 ? -3 : 0); iy <= (SPH_DIM == 3 ? 3 : 0); iy++)
                for (int iz = -3; iz <= 3; iz++) {
                    const double r[3] = {-ix * dx, -iy * dx, -iz * dx}; /* r_i - r_j */
                    const double rr2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                    if (rr2 == 0 || !(rr2 < (double)k->fourh2))
                        continue;
                    const double zj = zi + iz * dx;
                    if (zj > H + 1e-9) /* above the surface: air */
                        continue;
                    const double rho_j = 1000.0 * pow(1 + a * (H - zj), 1 / 7.0);
                    sph_real w, f;
                    kernel_eval(k, KERNEL_CUBIC, (sph_real)rr2, &w, &f);
                    pair_term(f, r, rho_i, rho_j, mass, mass, R(1.0), &di, &dj);
                    sum[member] += di;
                }
    }
    printf("still column: sum D_i: Molteni %.6g, Fourtakas %.6g (kg/m^3/s)\n",
           sum[DENSITY_DIFFUSION_MOLTENI], sum[DENSITY_DIFFUSION_FOURTAKAS]);
    /* Molteni's is of the order of delta h c0 x the second difference of
     * rho: not small against the rates it perturbs */
    CHECK(fabs(sum[DENSITY_DIFFUSION_MOLTENI]) > 1e-4);
    /* Fourtakas's remainder is second order: relative to Molteni's, of the
     * order of x = rho0 g dz / B over the kernel (0.0045 here; measured
     * 0.0015 in 2D and 3D), where a wrong sign would leave 1 or 2 */
    const double x2h = (double)k->dd_a * 2 * (double)k->h;
    printf("Fourtakas/Molteni = %.3g, x over 2h = %.3g\n",
           fabs(sum[DENSITY_DIFFUSION_FOURTAKAS] / sum[DENSITY_DIFFUSION_MOLTENI]), x2h);
    CHECK(fabs(sum[DENSITY_DIFFUSION_FOURTAKAS]) < x2h * fabs(sum[DENSITY_DIFFUSION_MOLTENI]));
    linear_field();
    inner_flags();
    return check_summary("test_density_diffusion");
}
