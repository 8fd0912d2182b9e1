/* Particle shifting (issue 15): the Fickian form of Lind et al. (2012) with
 * the diffusion coefficient of Skillen et al. (2013), applied after every
 * step to the fluid's positions,
 *   dr_i = -A h |u_i| dt grad C_i,  grad C_i = sum_j V_j grad_i W_ij,
 * over every neighbour, boundary particles included (the walls count as
 * concentration: fluid is not drawn into them). The free surface, where
 * the concentration falls off although the particles are well spread, is
 * told by the divergence of position,
 *   div r_i = sum_j V_j (r_j - r_i) . grad_i W_ij  (about the dimension
 *   inside the fluid, less at the surface),
 * and the shift scaled by (div r - t)/(D - t), t = SHIFT_SURFACE_2D or _3D,
 * D the dimension: none at and near the surface (below t), the whole shift
 * one support inside (the ramp of Mokos et al. 2017, DualSPHysics's). A
 * shift is at most SHIFT_MAX_FRACTION of the spacing. */
#ifndef SPH_SHIFTING_H
#define SPH_SHIFTING_H

#include <math.h>

#include "../run.h"

#define SHIFT_SURFACE_2D 1.5
#define SHIFT_SURFACE_3D 2.75
#define SHIFT_MAX_FRACTION 0.1

/* The sums (a sweep over every pair with a fluid particle), then every
 * fluid particle shifted: after the step, with dt the step taken. */
void shifting_apply(struct sph_run *run, sph_real dt);

/* Pair (i, j), d = r_i - r_j and f = grad_i W_ij, into both sums (V the
 * other's volume; for j grad_j W = -f, r_i - r_j = d). */
static inline void shifting_pair(struct sph_particles *p, int i, int j, sph_real dx,
                                 SPH_3D(sph_real dy,) sph_real dz, sph_real fx,
                                 SPH_3D(sph_real fy,) sph_real fz)
{
    const sph_real vi = p->pvol[i], vj = p->pvol[j];
    const sph_real df = dx * fx SPH_3D(+dy * fy) + dz * fz;
    p->shift_cx[i] += vj * fx;
    SPH_3D(p->shift_cy[i] += vj * fy;)
    p->shift_cz[i] += vj * fz;
    p->shift_div[i] -= vj * df;
    p->shift_cx[j] -= vi * fx;
    SPH_3D(p->shift_cy[j] -= vi * fy;)
    p->shift_cz[j] -= vi * fz;
    p->shift_div[j] -= vi * df;
}

/* The shift of fluid particle i from its sums: A the coefficient, h, the
 * step dt and the spacing s (for the cap); into d[SPH_DIM] (x, [y,] z). */
static inline void shifting_delta(const struct sph_particles *p, size_t i, sph_real a, sph_real h,
                                  sph_real dt, sph_real s, sph_real d[SPH_DIM])
{
    const sph_real t = (sph_real)(SPH_DIM == 3 ? SHIFT_SURFACE_3D : SHIFT_SURFACE_2D);
    const sph_real speed = r_sqrt(p->u[i] * p->u[i] SPH_3D(+p->v[i] * p->v[i]) + p->w[i] * p->w[i]);
    sph_real ramp = (p->shift_div[i] - t) / ((sph_real)SPH_DIM - t);
    ramp = ramp < R(0.0) ? R(0.0) : ramp > R(1.0) ? R(1.0) : ramp;
    const sph_real k = -a * h * speed * dt * ramp;
    const sph_real c[SPH_DIM] = {p->shift_cx[i], SPH_3D(p->shift_cy[i], ) p->shift_cz[i]};
    sph_real n2 = R(0.0);
    for (int q = 0; q < SPH_DIM; q++) {
        d[q] = k * c[q];
        n2 += d[q] * d[q];
    }
    const sph_real cap = (sph_real)SHIFT_MAX_FRACTION * s;
    if (n2 > cap * cap) {
        const sph_real scale = cap / r_sqrt(n2);
        for (int q = 0; q < SPH_DIM; q++)
            d[q] *= scale;
    }
}

#endif
