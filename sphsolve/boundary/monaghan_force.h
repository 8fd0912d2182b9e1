/* The repulsive wall force of Monaghan & Kos (1999) as SPHysics applies it
 * (SOLVER_SPEC.md §4.7): the acceleration of a fluid particle f near a
 * boundary particle b, along b's wall normal n, with t the wall tangent:
 *   psi = r_fb . n (distance from the wall), xi = r_fb . t - its
 *   normal part (offset along the wall), delta the spacing to b's
 *   neighbour on that side, q = psi/2h;
 *   for 0 < q < 1 and |xi| < delta:
 *     f = n (1 + cos(pi |xi|/delta))/2 A (eps_z + eps_dyn) (1 - q)/sqrt(q)
 *   with A = (0.01 c_f^2/beta^2 - c_f u_n/beta)/h for a receding particle
 *   (u_n = v_fb . n > 0), 0.01 c_f^2/(beta^2 h) otherwise; eps_z weighs
 *   the depth of b below the still-water level, eps_dyn the approach
 *   speed, 40 |u_n|/c0 up to 1. Zero elsewhere. */
#ifndef SPH_MONAGHAN_FORCE_H
#define SPH_MONAGHAN_FORCE_H

#include "../run.h"

/* the boundary particle's wall: unit normal and tangent, the distances to
 * its previous and next neighbours along the wall, its height and velocity */
struct monaghan_wall {
    sph_real xn, zn, xt, zt;
    sph_real d_prev, d_next;
    sph_pos z; /* in position precision: the depth weight is formed in it */
    sph_real u, w;
};

/* (drx, drz) = r_f - r_b, (dux, duz) = v_f - v_b; cs_f and z_f: the fluid
 * particle's sound speed and height. Writes the acceleration of f. */
SPH_PAIR_FN void monaghan_force(const struct sph_params *k, const struct monaghan_wall *b,
                                sph_pos drx, sph_pos drz, sph_real dux, sph_real duz,
                                sph_real cs_f, sph_pos z_f, sph_real *fx, sph_real *fz)
{
    const sph_real psi = (sph_real)(drx * b->xn + drz * b->zn);
    const sph_real drx_p = (sph_real)(drx - psi * b->xn), drz_p = (sph_real)(drz - psi * b->zn);
    const sph_real xi = drx_p * b->xt + drz_p * b->zt;
    const sph_real delta = xi > 0 ? b->d_next : b->d_prev;
    sph_real q;
    if (psi > 0)
        q = psi * k->one_over_2h;
    else if (psi < 0)
        q = R(0.2) * r_fabs(psi) * k->one_over_2h;
    else
        q = k->h * R(1.0e-3) * k->one_over_2h;
    *fx = *fz = R(0.0);
    if (!(q < R(1.0) && psi > 0 && r_fabs(xi) < delta))
        return;
    const sph_real un = dux * b->xn + duz * b->zn;
    sph_real app;
    if (un > 0)
        app = (R(0.01) * cs_f * cs_f * k->one_over_beta_coef2 - cs_f * un * k->one_over_beta_coef) *
              k->one_over_h;
    else
        app = R(0.01) * (cs_f * cs_f * k->one_over_beta_coef2) * k->one_over_h;
    const sph_pos depth = R(1.0) - b->z / k->h_swl;
    sph_real eps_z = (sph_real)(depth < 0 ? -depth : depth);
    const sph_real dyn = (b->u * b->u + b->w * b->w) / (R(2.0) * r_fabs(k->grz) * k->h_swl);
    if (eps_z > R(1.0) - R(0.02))
        eps_z = R(1.0);
    else if (z_f > k->h_swl)
        eps_z = R(0.02) + dyn;
    else
        eps_z = R(0.02) + eps_z + dyn;
    const sph_real eps_dyn = un > 0 ? R(0.0) : r_min(R(1.0), R(40.) * r_fabs(un) / k->cs0);
    const sph_real appc = app * (eps_z + eps_dyn);
    const sph_real facp =
        R(0.5) * (R(1.) + r_cos(k->pi * r_fabs(xi) / delta)) * (appc * (R(1.0) - q) / r_sqrt(q));
    *fx = b->xn * facp;
    *fz = b->zn * facp;
}

#endif
