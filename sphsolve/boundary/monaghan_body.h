/* The repulsive wall force where floating bodies move (SOLVER_SPEC.md
 * §9.4): the force of monaghan_force.h between a particle a and the wall
 * of boundary particle b, where a is a fluid particle or a body's
 * particle. For a fluid particle it is monaghan_force's, with the factor
 * A (eps_z + eps_dyn) taken times (1 - q)/sqrt(q) as one factor and the
 * mass ratio vnorm_mass applied (the legacy's floating-body variant). For
 * a body's particle against another body's or a fixed wall (contact):
 *  - the repulsion is that of the reference sound speed c0, half its
 *    square when receding, ten times the approach speed otherwise, and a
 *    particle that crossed the wall (q < 0.2, b not a wall's end) is
 *    pushed back as from h/1000;
 *  - the depth weight is 1 plus the dynamic head;
 *  - between faces that slide along each other (|t_a . t_b| >= 0.6) a
 *    Coulomb friction acts along b's tangent: static below the threshold
 *    speed u_max (at most the body's other forces along the face, per
 *    particle in friction), blending linearly to the dynamic mu F_n up to
 *    2 u_max, dynamic beyond; it enters a's force per unit mass and the
 *    bodies' friction sums (the reaction on b's body, when b is one).
 * Scalar, in the legacy's operation order. */
#ifndef SPH_MONAGHAN_BODY_H
#define SPH_MONAGHAN_BODY_H

#include "monaghan_force.h"

/* the friction sums of body particle k (case order) or of its body */
static inline void monaghan_body_friction(struct sph_run *run, int k, sph_real fx, sph_real fz,
                                          int counted)
{
    struct sph_bodies *bs = &run->bodies;
#if SPH_LEGACY_EXACT
    /* one thread: the bodies' sums in the sweep's order, as the legacy */
    struct sph_body *bd = &bs->v[bs->of[k]];
    bd->x_fric = bd->x_fric + fx;
    bd->z_fric = bd->z_fric + fz;
    bd->n_fric += counted;
#else
    /* per particle (its thread's alone: sweep.h), summed in case order */
    const int e = k - bs->nbfm;
    bs->fric_x[e] = bs->fric_x[e] + fx;
    bs->fric_z[e] = bs->fric_z[e] + fz;
    bs->fric_n[e] += counted;
#endif
}

/* a and b: storage slots; (drx, drz) = r_a - r_b, (dux, duz) = v_a - v_b.
 * Writes the force per unit mass on a (to be multiplied by the other
 * side's mass or density, as the pair body does). */
static inline void monaghan_body_force(struct sph_run *run, int a, int b, sph_pos drx, sph_pos drz,
                                       sph_real dux, sph_real duz, sph_real *fx, sph_real *fz)
{
    const struct sph_params *k = &run->par;
    const struct sph_particles *p = &run->p;
    const struct sph_walls *s = &run->walls;
    const int kb = p->id[b], ka = p->id[a];
    const int fluid = a >= k->nb;
    const sph_real xn = s->xn[kb], zn = s->zn[kb], xt = s->xt[kb], zt = s->zt[kb];
    const sph_real psi = (sph_real)(drx * xn + drz * zn);
    const sph_real drx_p = (sph_real)(drx - psi * xn), drz_p = (sph_real)(drz - psi * zn);
    const sph_real xi = drx_p * xt + drz_p * zt;
    const sph_real delta = xi > R(0.0) ? s->d_next[kb] : s->d_prev[kb];
    const sph_real prx = r_fabs(xi) / delta;
    sph_real q = psi > R(0.0)   ? psi * k->one_over_2h
                 : psi < R(0.0) ? R(0.2) * r_fabs(psi) * k->one_over_2h
                                : k->h * R(1.0e-3) * k->one_over_2h;
    *fx = *fz = R(0.0);
    if (!(q < R(1.0) && r_fabs(xi) < delta && ((fluid && psi > R(0.0)) || !fluid)))
        return;
    const sph_real un = dux * xn + duz * zn;
    sph_real app;
    if (fluid) {
        const sph_real c = p->cs[a];
        app = un > R(0.0) ? (R(0.01) * c * c * k->one_over_beta_coef2 -
                             c * un * k->one_over_beta_coef) *
                                k->one_over_h
                          : R(0.01) * (c * c * k->one_over_beta_coef2) * k->one_over_h;
    } else {
        const sph_real c = k->cs0;
        if (un > R(0.0)) {
            const sph_real c2 = R(0.5) * r_fabs(c * c);
            app = (R(0.01) * c2 * k->one_over_beta_coef2 - c * un * k->one_over_beta_coef) *
                  k->one_over_h;
        } else {
            const sph_real c2 = R(0.0);
            app = (R(0.01) * c2 * k->one_over_beta_coef2 -
                   R(10.0) * c * un * k->one_over_beta_coef) *
                  k->one_over_h;
        }
        /* crossed the wall: pushed back hard (not at a wall's end) */
        if (q < R(0.2) && kb != s->prev[kb] && kb != s->next[kb]) {
            q = k->h * R(1.0e-3) * k->one_over_2h;
            q = q * q;
        }
    }
    const sph_real eps_min = R(0.02);
    const sph_pos depth = R(1.0) - p->z[b] / k->h_swl;
    sph_real eps_z = (sph_real)(depth < 0 ? -depth : depth);
    const sph_real dyn = (p->u[b] * p->u[b] + p->w[b] * p->w[b]) / (R(2.0) * r_fabs(k->grz) * k->h_swl);
    if (fluid) {
        if (eps_z > R(1.0) - eps_min)
            eps_z = R(1.0);
        else if (p->z[a] > k->h_swl)
            eps_z = eps_min + dyn;
        else
            eps_z = eps_min + eps_z + dyn;
    } else {
        eps_z = R(1.0) + dyn;
    }
    sph_real eps_dyn = un > R(0.0) ? R(0.0) : R(40.) * r_fabs(un) / k->cs0;
    if (eps_dyn > R(1.0))
        eps_dyn = R(1.0);
    const sph_real appc = app * (eps_z + eps_dyn);
    const sph_real q_fn = (R(1.0) - q) / r_sqrt(q);
    const sph_real facp =
        R(0.5) * (R(1.) + monaghan_cos(k->pi * r_fabs(xi) / delta)) * (appc * q_fn) * k->vnorm_mass;
    *fx = xn * facp;
    *fz = zn * facp;
    if (fluid)
        return;

    /* contact friction: a is a body's particle */
    struct sph_bodies *bs = &run->bodies;
    const struct sph_body *bd = &bs->v[bs->of[ka]];
    const sph_real fmax = appc * q_fn * k->vnorm_mass;
    const sph_real chi = R(1.0) - prx;
    const sph_real tdt = r_fabs(s->xt[ka] * xt + s->zt[ka] * zt);
    sph_real mu = bd->friction, facp_f = fmax;
    if (tdt < R(0.6)) { /* not sliding faces: neither repulsion nor friction */
        mu = R(0.0);
        *fx = *fz = R(0.0);
        facp_f = R(0.0);
    }
    const sph_real up = dux * xt + duz * zt;
    const sph_real sgn = up > R(0.0) ? R(1.0) : up < R(0.0) ? R(-1.0) : R(0.0);
    const sph_real fs = bd->x_nonfric * xt + bd->z_nonfric * zt;
    const sph_real fs_abs = r_fabs(fs);
    const sph_real f_dyn = mu * facp_f * p->m[a];
    const sph_real ratio = r_fabs(up) * bs->one_over_u_parallel_max;
    sph_real f;
    if (ratio < R(1.0)) {
        f = -(sgn * chi * r_min(f_dyn, fs_abs));
    } else if (ratio < R(2.0)) {
        const sph_real f_sd = fs_abs + (f_dyn - fs_abs) * (ratio - R(1.0));
        f = -(sgn * chi * r_min(f_dyn, f_sd));
    } else {
        f = -(sgn * chi * f_dyn);
    }
    const sph_real ffx = f * xt, ffz = f * zt;
    const int counted = chi > R(0.5) && tdt > R(0.6);
    monaghan_body_friction(run, ka, ffx, ffz, counted);
    *fx = *fx + ffx / p->m[a];
    *fz = *fz + ffz / p->m[a];
    if (bs->of[kb] >= 0)
        monaghan_body_friction(run, kb, -ffx, -ffz, counted);
}

#endif
