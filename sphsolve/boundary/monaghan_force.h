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

/* cos x for 0 <= x < pi, the wall force's (1 + cos(pi |xi|/delta))/2: the
 * legacy-exact build takes the library's, as the legacy; the default build
 * a polynomial of its own, so that the pass over a batch's wall pairs
 * vectorises (pair_repulsive.h) and every build computes the same value:
 * cos x = -sin(x - pi/2), the Taylor series of sin to t^21, whose
 * remainder on |t| <= pi/2 is below 2e-18 (test_monaghan checks it
 * against the library to 1e-15). */
SPH_PAIR_FN sph_real monaghan_cos(sph_real x)
{
#if SPH_LEGACY_EXACT
    return r_cos(x);
#else
    const sph_real t = x - R(1.57079632679489661923), t2 = t * t;
    sph_real s = R(1.0) / R(51090942171709440000.0); /* 1/21! */
    s = R(1.0) / R(121645100408832000.0) - t2 * s;    /* 1/19! */
    s = R(1.0) / R(355687428096000.0) - t2 * s;       /* 1/17! */
    s = R(1.0) / R(1307674368000.0) - t2 * s;         /* 1/15! */
    s = R(1.0) / R(6227020800.0) - t2 * s;            /* 1/13! */
    s = R(1.0) / R(39916800.0) - t2 * s;              /* 1/11! */
    s = R(1.0) / R(362880.0) - t2 * s;                /* 1/9! */
    s = R(1.0) / R(5040.0) - t2 * s;                  /* 1/7! */
    s = R(1.0) / R(120.0) - t2 * s;                   /* 1/5! */
    s = R(1.0) / R(6.0) - t2 * s;                     /* 1/3! */
    s = R(1.0) - t2 * s;
    return -(t * s);
#endif
}

/* (drx, drz) = r_f - r_b, (dux, duz) = v_f - v_b; cs_f and z_f: the fluid
 * particle's sound speed and height. Writes the acceleration of f. Free
 * of branches (each choice a selection), so that it vectorises: for pairs
 * out of the force's reach the force is computed from values that do not
 * matter, and then zero is taken instead. */
SPH_PAIR_FN void monaghan_force(const struct sph_params *k, const struct monaghan_wall *b,
                                sph_pos drx, sph_pos drz, sph_real dux, sph_real duz,
                                sph_real cs_f, sph_pos z_f, sph_real *fx, sph_real *fz)
{
    const sph_real psi = (sph_real)(drx * b->xn + drz * b->zn);
    const sph_real drx_p = (sph_real)(drx - psi * b->xn), drz_p = (sph_real)(drz - psi * b->zn);
    const sph_real xi = drx_p * b->xt + drz_p * b->zt;
    const sph_real delta = xi > 0 ? b->d_next : b->d_prev;
    /* every comparison and every choice's value formed, then selections: a
     * comparison or a load only in a branch not taken keeps the branch (it
     * could trap where the branch would not), and the pass over a batch's
     * wall pairs is then not vectorised */
    const int ahead = psi > 0, behind = psi < 0;
    const sph_real q_ahead = psi * k->one_over_2h;
    const sph_real q_behind = R(0.2) * r_fabs(psi) * k->one_over_2h;
    const sph_real q_on = k->h * R(1.0e-3) * k->one_over_2h;
    const sph_real q = ahead ? q_ahead : behind ? q_behind : q_on;
    const int reach = (q < R(1.0)) & ahead & (r_fabs(xi) < delta);
    const sph_real un = dux * b->xn + duz * b->zn;
    const int receding = un > 0;
    const sph_real app_out =
        (R(0.01) * cs_f * cs_f * k->one_over_beta_coef2 - cs_f * un * k->one_over_beta_coef) *
        k->one_over_h;
    const sph_real app_in = R(0.01) * (cs_f * cs_f * k->one_over_beta_coef2) * k->one_over_h;
    const sph_real app = receding ? app_out : app_in;
    const sph_pos depth = R(1.0) - b->z / k->h_swl;
    const sph_real eps_d = (sph_real)(depth < 0 ? -depth : depth);
    const sph_real dyn = (b->u * b->u + b->w * b->w) / (R(2.0) * r_fabs(k->grz) * k->h_swl);
    const int deep = eps_d > R(1.0) - R(0.02), above = z_f > k->h_swl;
    const sph_real eps_z = deep    ? R(1.0)
                           : above ? R(0.02) + dyn
                                   : R(0.02) + eps_d + dyn;
    const sph_real eps_fast = r_min(R(1.0), R(40.) * r_fabs(un) / k->cs0);
    const sph_real eps_dyn = receding ? R(0.0) : eps_fast;
    const sph_real appc = app * (eps_z + eps_dyn);
    const sph_real facp = R(0.5) * (R(1.) + monaghan_cos(k->pi * r_fabs(xi) / delta)) *
                          (appc * (R(1.0) - q) / r_sqrt(q));
    *fx = reach ? b->xn * facp : R(0.0);
    *fz = reach ? b->zn * facp : R(0.0);
}

#endif
