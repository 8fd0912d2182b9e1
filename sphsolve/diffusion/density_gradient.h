/* The renormalised density gradient of delta-SPH (Antuono et al. 2010),
 * formed before every force sweep for its density diffusion term
 * (density_diffusion.h), over pairs of two fluid particles:
 *   <grad rho>_i = A_i^-1 sum_j V_j (rho_j - rho_i) grad_i W_ij,
 *   A_i = sum_j V_j grad_i W_ij (x) (r_j - r_i),
 * exact for a linear density field wherever A_i is invertible (at a free
 * surface too: the renormalisation is what makes it so). With grad_i W =
 * F r_ij (r_ij = r_i - r_j, F < 0) A_i = -sum_j V_j F r_ij (x) r_ij is
 * symmetric: its upper triangle is kept. A particle whose A is near
 * singular (det A below DSPH_DET_MIN of the full support's 1: a splash
 * with a few neighbours) takes a zero gradient, and its pairs Molteni's
 * term. Boundary particles keep zero. */
#ifndef SPH_DENSITY_GRADIENT_H
#define SPH_DENSITY_GRADIENT_H

#include "../run.h"

#define DSPH_DET_MIN R(0.01)

/* The gradient of every fluid particle into dsph_gx, [dsph_gy,] dsph_gz
 * (the sweep of filter/filter_batch.h over the fluid's pairs). */
void density_gradient(struct sph_run *run);

/* Pair (i, j) of two fluid particles, d = r_i - r_j and f = grad_i W_ij,
 * into both sums (the other side's vectors carry two signs that cancel). */
static inline void dsph_pair(struct sph_particles *p, int i, int j, sph_real dx,
                             SPH_3D(sph_real dy,) sph_real dz, sph_real fx,
                             SPH_3D(sph_real fy,) sph_real fz)
{
    const sph_real dr = p->rho[j] - p->rho[i];
    const int side[2] = {i, j};
    for (int s = 0; s < 2; s++) {
        const int a = side[s];
        const sph_real v = p->pvol[side[1 - s]];
        p->dsph_xx[a] -= v * fx * dx;
        p->dsph_xz[a] -= v * fx * dz;
        p->dsph_zz[a] -= v * fz * dz;
        SPH_3D(p->dsph_xy[a] -= v * fx * dy; p->dsph_yy[a] -= v * fy * dy;
               p->dsph_yz[a] -= v * fy * dz;)
        p->dsph_gx[a] += v * dr * fx;
        SPH_3D(p->dsph_gy[a] += v * dr * fy;)
        p->dsph_gz[a] += v * dr * fz;
    }
}

/* The sums of particle i into its gradient: A^-1 g, or zero */
static inline void dsph_finish(struct sph_particles *p, size_t i)
{
#if SPH_DIM == 3
    const sph_real a = p->dsph_xx[i], b = p->dsph_xy[i], c = p->dsph_xz[i];
    const sph_real d = p->dsph_yy[i], e = p->dsph_yz[i], f = p->dsph_zz[i];
    /* the symmetric [a b c; b d e; c e f]'s cofactors */
    const sph_real c11 = d * f - e * e, c12 = c * e - b * f, c13 = b * e - c * d;
    const sph_real c22 = a * f - c * c, c23 = b * c - a * e, c33 = a * d - b * b;
    const sph_real det = a * c11 + b * c12 + c * c13;
    const sph_real gx = p->dsph_gx[i], gy = p->dsph_gy[i], gz = p->dsph_gz[i];
    if (!(det > DSPH_DET_MIN)) {
        p->dsph_gx[i] = p->dsph_gy[i] = p->dsph_gz[i] = R(0.0);
        return;
    }
    const sph_real inv = R(1.0) / det;
    p->dsph_gx[i] = (c11 * gx + c12 * gy + c13 * gz) * inv;
    p->dsph_gy[i] = (c12 * gx + c22 * gy + c23 * gz) * inv;
    p->dsph_gz[i] = (c13 * gx + c23 * gy + c33 * gz) * inv;
#else
    const sph_real a = p->dsph_xx[i], b = p->dsph_xz[i], d = p->dsph_zz[i];
    const sph_real det = a * d - b * b;
    const sph_real gx = p->dsph_gx[i], gz = p->dsph_gz[i];
    if (!(det > DSPH_DET_MIN)) {
        p->dsph_gx[i] = p->dsph_gz[i] = R(0.0);
        return;
    }
    const sph_real inv = R(1.0) / det;
    p->dsph_gx[i] = (d * gx - b * gz) * inv;
    p->dsph_gz[i] = (a * gz - b * gx) * inv;
#endif
}

#endif
