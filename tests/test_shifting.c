/* Particle shifting (shifting/shifting.h), 2D build and (the same source
 * with SPH_DIM=3) 3D, on a block of fluid on a regular lattice (spacing
 * s, h = 1.3 s, Wendland) with free surfaces on every side, the sums
 * formed pair by pair over every pair (brute force):
 *  - deep inside, div r is the dimension (the kernel's normalisation: sum
 *    V (r_j - r_i) . grad W = D for a full support) to 4 % (the lattice
 *    sum at h = 1.3 s falls 2.6 % short in 2D, 2.1 % in 3D), and an
 *    undisturbed particle's grad C vanishes by symmetry: no shift;
 *  - a particle displaced from its site by e is shifted back: the shift
 *    points against e, is shorter than e, and is A h |u| dt grad C;
 *  - at the free surface (the top row) grad C is large, pointing into the
 *    fluid, but div r is below the threshold: no shift;
 *  - a shift never exceeds a tenth of the spacing. */
#include "check.h"
#include "kernel/kernel.h"
#include "particles.h"
#include "shifting/shifting.h"

static struct sph_run run;

int main(void)
{
    printf("%s build\n", SPH_DIM_NAME);
    struct sph_params *k = &run.par;
    struct sph_particles *p = &run.p;
    struct sph_err err;
    const double s = 0.01;
    k->h = (sph_real)(1.3 * s);
    k->h2 = k->h * k->h;
    k->one_over_h = R(1.0) / k->h;
    k->fourh2 = R(4.0) * k->h2;
    CHECK(kernel_init(k, KERNEL_WENDLAND, (sph_real)M_PI) == 0);
    const int nx = 11, ny = SPH_DIM == 3 ? 11 : 1, nz = 11;
    const size_t n = (size_t)nx * (size_t)ny * (size_t)nz;
    CHECK(particles_alloc(p, n, &err) == SPH_OK);
    sph_real **a[] = {&p->shift_cx, &p->shift_cz, &p->shift_div, SPH_3D(&p->shift_cy, )};
    for (size_t q = 0; q < sizeof a / sizeof a[0]; q++)
        CHECK((*a[q] = calloc(n, sizeof(sph_real))) != NULL);
    size_t i = 0, centre = 0, top = 0;
    for (int iz = 0; iz < nz; iz++)
        for (int iy = 0; iy < ny; iy++)
            for (int ix = 0; ix < nx; ix++, i++) {
                p->x[i] = ix * s;
                SPH_3D(p->y[i] = iy * s;)
                p->z[i] = iz * s;
                p->rho[i] = 1000;
                p->m[i] = (sph_real)(1000 * pow(s, SPH_DIM));
                p->pvol[i] = p->m[i] / p->rho[i];
                p->u[i] = 1; /* |u| = 1 m/s */
                const int mid = ix == nx / 2 && (SPH_DIM == 2 || iy == ny / 2);
                if (mid && iz == nz / 2)
                    centre = i;
                if (mid && iz == nz - 1)
                    top = i;
            }
    /* the sums over every pair: d = r_i - r_j, f = grad_i W */
#define SUMS()                                                                                    \
    do {                                                                                          \
        for (size_t q = 0; q < n; q++) {                                                          \
            p->shift_cx[q] = p->shift_cz[q] = p->shift_div[q] = 0;                                \
            SPH_3D(p->shift_cy[q] = 0;)                                                           \
        }                                                                                         \
        for (size_t pi = 0; pi < n; pi++)                                                         \
            for (size_t pj = pi + 1; pj < n; pj++) {                                              \
                const double dx = p->x[pi] - p->x[pj], dz = p->z[pi] - p->z[pj];                  \
                double dy = 0;                                                                    \
                SPH_3D(dy = p->y[pi] - p->y[pj];)                                                 \
                const double rr2 = dx * dx + dy * dy + dz * dz;                                   \
                if (!(rr2 < (double)k->fourh2))                                                   \
                    continue;                                                                     \
                sph_real w, f;                                                                    \
                kernel_eval(k, KERNEL_WENDLAND, (sph_real)rr2, &w, &f);                           \
                shifting_pair(p, (int)pi, (int)pj, (sph_real)dx, SPH_3D((sph_real)dy, )(sph_real)dz, \
                              f * (sph_real)dx, SPH_3D(f * (sph_real)dy, ) f * (sph_real)dz);     \
            }                                                                                     \
    } while (0)
    SUMS();
    const sph_real A = 2, dt = R(1e-3);
    sph_real d[SPH_DIM];
    printf("centre: div r = %.6g (want %d), |grad C| = %.3g\n", (double)p->shift_div[centre],
           SPH_DIM, (double)hypot(p->shift_cx[centre], p->shift_cz[centre]));
    CHECK_NEAR(p->shift_div[centre], SPH_DIM, 0.04 * SPH_DIM);
    shifting_delta(p, centre, A, k->h, dt, (sph_real)s, d);
    for (int q = 0; q < SPH_DIM; q++)
        CHECK_NEAR(d[q], 0, 1e-15);

    /* the top row: a free surface */
    shifting_delta(p, top, A, k->h, dt, (sph_real)s, d);
    printf("surface: div r = %.4g, grad C = (%.3g, %.3g), shift (%.3g, %.3g)\n",
           (double)p->shift_div[top], (double)p->shift_cx[top], (double)p->shift_cz[top],
           (double)d[0], (double)d[SPH_DIM - 1]);
    CHECK(p->shift_div[top] < (SPH_DIM == 3 ? SHIFT_SURFACE_3D : SHIFT_SURFACE_2D));
    CHECK(p->shift_cz[top] < -1.0); /* into the fluid: the concentration falls upwards */
    for (int q = 0; q < SPH_DIM; q++)
        CHECK(d[q] == 0);

    /* the centre displaced by e = (0.2, [0.1,] -0.15) s */
    const double e[3] = {0.2 * s, 0.1 * s, -0.15 * s};
    p->x[centre] += (sph_real)e[0];
    SPH_3D(p->y[centre] += (sph_real)e[1];)
    p->z[centre] += (sph_real)e[2];
    SUMS();
    shifting_delta(p, centre, A, k->h, dt, (sph_real)s, d);
    const double ee[SPH_DIM] = {e[0], SPH_3D(e[1], ) e[2]};
    double dot = 0, dn = 0, en = 0;
    for (int q = 0; q < SPH_DIM; q++) {
        dot += d[q] * ee[q];
        dn += d[q] * d[q];
        en += ee[q] * ee[q];
    }
    const double cosine = dot / sqrt(dn * en);
    printf("displaced by |e| = %.3g s: shift %.3g s, cos(shift, e) = %.4f\n", sqrt(en) / s,
           sqrt(dn) / s, cosine);
    CHECK(cosine < -0.9); /* back towards the site */
    CHECK(sqrt(dn) < sqrt(en));
    /* and it is A h |u| dt grad C (below the cap, div r near D) */
    const double ramp = ((double)p->shift_div[centre] - (SPH_DIM == 3 ? SHIFT_SURFACE_3D : SHIFT_SURFACE_2D)) /
                        (SPH_DIM - (SPH_DIM == 3 ? SHIFT_SURFACE_3D : SHIFT_SURFACE_2D));
    CHECK_NEAR(d[0], -(double)A * (double)k->h * 1.0 * (double)dt * fmin(ramp, 1.0) * (double)p->shift_cx[centre],
               1e-12 * s);
    /* a hundredfold speed: the cap */
    for (size_t q = 0; q < n; q++)
        p->u[q] = 100;
    shifting_delta(p, centre, A, k->h, R(1.0), (sph_real)s, d);
    dn = 0;
    for (int q = 0; q < SPH_DIM; q++)
        dn += d[q] * d[q];
    printf("capped: shift %.6g s\n", sqrt(dn) / s);
    CHECK_NEAR(sqrt(dn), SHIFT_MAX_FRACTION * s, 1e-12 * s);
    for (size_t q = 0; q < sizeof a / sizeof a[0]; q++) {
        free(*a[q]);
        *a[q] = NULL;
    }
    particles_free(p);
    return check_summary("test_shifting");
}
