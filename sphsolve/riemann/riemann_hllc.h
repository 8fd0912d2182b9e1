/* The approximate Riemann solver of a particle pair (SOLVER_SPEC.md §9.8):
 * the states of i (left) and j (right), optionally reconstructed at the
 * pair's midpoint (MUSCL with the beta-minmod limiter), turned into the
 * pair's frame (normal along r_j - r_i), the star region estimated from
 * the equation of state (Tait: the two-rarefaction estimate in sound
 * speeds; Morris and the ideal gas: the acoustic solver), the wave speeds
 * from it (a shock where the star pressure exceeds a side's), and the
 * HLLC fan sampled at the speed of the pair's mean velocity (Toro 1999).
 * The result, back in the frame of the domain, is the interface state
 * the conservative formulation's fluxes use (riemann_sweep.c).
 *
 * Every expression keeps the legacy's operation order: in the
 * legacy-exact build the last bits are the legacy's. */
#ifndef SPH_RIEMANN_HLLC_H
#define SPH_RIEMANN_HLLC_H

#include "../eos/eos.h"
#include "../run.h"

/* a side's state: density, velocity and total energy per volume
 * E = rho (e + |u|^2/2) */
struct riemann_side {
    sph_real rho, u, w, e;
};

/* the interface state: density, velocity, pressure, total energy per
 * volume, and u0 = the mean of the two sides' velocities */
struct riemann_star {
    sph_real rho, u, w, p, e, u0, w0;
};

/* The beta-minmod limiter of one field (Toro 2001, p. 208): di, dj the
 * two sides' extrapolations to the midpoint, dphi = phi_j - phi_i. Both
 * sides take the limited value L; where L overshoots dphi (beyond it in
 * the direction of dj's sign), the side with the larger extrapolation
 * (smaller, for dj <= 0) takes half of dphi and the other none. */
SPH_PAIR_FN void riemann_limiter(sph_real beta, sph_real di, sph_real dj, sph_real dphi,
                                 sph_real *li, sph_real *lj)
{
    if (dj > R(0.0)) {
        const sph_real a = r_min(beta * di, dj), b = r_min(di, beta * dj);
        /* max(0, a, b), the first of equals kept */
        sph_real l = R(0.0);
        l = a > l ? a : l;
        l = b > l ? b : l;
        if (l > dphi && r_fabs(l) > R(0.0)) {
            const int i_more = di > dj;
            *li = dphi * (i_more ? R(0.5) : R(0.0));
            *lj = dphi * (i_more ? R(0.0) : R(0.5));
        } else {
            *li = *lj = l;
        }
    } else {
        const sph_real a = r_max(beta * di, dj), b = r_max(di, beta * dj);
        sph_real l = R(0.0);
        l = a < l ? a : l;
        l = b < l ? b : l;
        if (l < dphi && r_fabs(l) > R(0.0)) {
            const int i_less = di < dj;
            *li = dphi * (i_less ? R(0.5) : R(0.0));
            *lj = dphi * (i_less ? R(0.0) : R(0.5));
        } else {
            *li = *lj = l;
        }
    }
}

/* the acoustic (linearised) star state of the Morris and ideal-gas
 * equations of state */
SPH_PAIR_FN void riemann_acoustic(sph_real rho_l, sph_real u_l, sph_real p_l, sph_real c_l,
                                  sph_real rho_r, sph_real u_r, sph_real p_r, sph_real c_r,
                                  sph_real *u_star, sph_real *p_star)
{
    const sph_real z_l = rho_l * c_l, z_r = rho_r * c_r;
    *u_star = (u_r * rho_r * c_r + u_l * rho_l * c_l - p_r + p_l) / (z_l + z_r);
    *p_star = (p_r * rho_l * c_l + p_l * rho_r * c_r - rho_l * c_l * rho_r * c_r * (u_r - u_l)) /
              (z_l + z_r);
}

/* q of a side's wave speed S = u -+ c q: 1 for a rarefaction, above 1
 * for a shock (the star pressure above the side's) */
SPH_PAIR_FN sph_real riemann_shock_q(const struct sph_run *run, sph_real rho, sph_real p,
                                     sph_real c, sph_real p_star, sph_real rho_star)
{
    const struct sph_params *k = &run->par;
    if (p_star < p || !(p_star > p))
        return R(1.0);
    if (SPH_OPT(run, eos) == EOS_IDEAL_GAS) {
        const sph_real rho_s = rho * r_pow(p_star / p, R(1.0) / k->gamma);
        return r_sqrt(((p - p_star) / ((rho / rho_s) - R(1.))) / (k->gamma * p));
    }
    const sph_real d = rho - rho_star;
    return d > R(0.0) ? r_sqrt((rho_star / rho) * (p_star - p) / d) / c : R(1.0);
}

/* HLLC: the state of the star region on the side of speed s (left: l,
 * right: r), the side's state rotated (u normal, w tangential) */
SPH_PAIR_FN void riemann_star_side(sph_real s, sph_real s_star, sph_real rho, sph_real u,
                                   sph_real w, sph_real e, sph_real p, struct riemann_star *o)
{
    const sph_real q = rho * ((s - u) / (s - s_star));
    o->rho = q;
    const sph_real rho_u = s_star * q, rho_w = w * q;
    o->e = q * ((e / rho) + (s_star - u) * (s_star + p / (rho * (s - u))));
    o->u = rho_u / o->rho;
    o->w = rho_w / o->rho;
}

/* the star region's estimate from the two sides' states in the pair's
 * frame (u normal, w tangential): the sides' pressures and sound speeds,
 * and the star velocity, pressure and density (Tait: the two-rarefaction
 * estimate in sound speeds, rho_star/rho0 = (c_star/c0)^(1/3); Morris and the
 * ideal gas: the acoustic solver) */
struct riemann_estimate {
    sph_real p_l, c_l, p_r, c_r, u_star, p_star, rho_star;
};

SPH_PAIR_FN void riemann_estimate(const struct sph_run *run, sph_real rho_l, sph_real u_l,
                                  sph_real w_l, sph_real e_l, sph_real rho_r, sph_real u_r,
                                  sph_real w_r, sph_real e_r, struct riemann_estimate *x)
{
    const struct sph_params *k = &run->par;
    x->rho_star = R(0.0);
    if (SPH_OPT(run, eos) != EOS_IDEAL_GAS) {
        eos_eval(run, rho_l, e_l, &x->p_l, &x->c_l);
        eos_eval(run, rho_r, e_r, &x->p_r, &x->c_r);
        if (SPH_OPT(run, eos) == EOS_TAIT) {
            x->u_star = R(0.5) * (u_l + u_r) + (x->c_l - x->c_r) / (k->gamma - R(1.));
            const sph_real c_star =
                R(0.5) * (x->c_l + x->c_r) + R(0.25) * (k->gamma - R(1.)) * (u_l - u_r);
            const sph_real ratio = r_pow(c_star / k->cs0, R(1.0) / R(3.0));
            x->rho_star = ratio * k->rho0;
            x->p_star = k->B * (powi_legacy(ratio, k->i_gamma) - R(1.));
        } else {
            riemann_acoustic(rho_l, u_l, x->p_l, x->c_l, rho_r, u_r, x->p_r, x->c_r, &x->u_star,
                             &x->p_star);
            x->rho_star = ((x->p_star - R(0.0)) / (k->cs0 * k->cs0)) + k->rho0;
        }
    } else {
        const sph_real te_l = e_l / rho_l - R(0.5) * (u_l * u_l + w_l * w_l);
        const sph_real te_r = e_r / rho_r - R(0.5) * (u_r * u_r + w_r * w_r);
        eos_eval(run, rho_l, te_l, &x->p_l, &x->c_l);
        eos_eval(run, rho_r, te_r, &x->p_r, &x->c_r);
        riemann_acoustic(rho_l, u_l, x->p_l, x->c_l, rho_r, u_r, x->p_r, x->c_r, &x->u_star,
                         &x->p_star);
    }
}

/* The interface state of the pair: l and r the two sides' states (already
 * reconstructed), (cos_t, sin_t) the unit vector from i to j. Returns 0,
 * or -1 when no region of the fan holds the sampling speed (a NaN state:
 * the legacy stops there). */
SPH_PAIR_FN int riemann_hllc(const struct sph_run *run, sph_real cos_t, sph_real sin_t,
                             const struct riemann_side *l, const struct riemann_side *r,
                             struct riemann_star *out)
{
    const sph_real u_l = l->u * cos_t + l->w * sin_t, w_l = -l->u * sin_t + l->w * cos_t;
    const sph_real u_r = r->u * cos_t + r->w * sin_t, w_r = -r->u * sin_t + r->w * cos_t;
    const sph_real rho_l = l->rho, rho_r = r->rho, e_l = l->e, e_r = r->e;
    const sph_real u0 = R(0.5) * (l->u + r->u), w0 = R(0.5) * (l->w + r->w);
    const sph_real u0_n = u0 * cos_t + w0 * sin_t;
    struct riemann_estimate x;
    riemann_estimate(run, rho_l, u_l, w_l, e_l, rho_r, u_r, w_r, e_r, &x);
    const sph_real p_l = x.p_l, c_l = x.c_l, p_r = x.p_r, c_r = x.c_r;
    const sph_real u_star = x.u_star, p_star = x.p_star, rho_star = x.rho_star;

    const sph_real s_l = u_l - c_l * riemann_shock_q(run, rho_l, p_l, c_l, p_star, rho_star);
    const sph_real s_r = u_r + c_r * riemann_shock_q(run, rho_r, p_r, c_r, p_star, rho_star);
    const sph_real s_star = u_star, xt = u0_n;
    struct riemann_star s;
    if (s_l > xt) {
        s.rho = rho_l;
        s.u = u_l;
        s.w = w_l;
        s.e = e_l;
    } else if (s_star >= xt) {
        riemann_star_side(s_l, s_star, rho_l, u_l, w_l, e_l, p_l, &s);
    } else if (s_r >= xt) {
        riemann_star_side(s_r, s_star, rho_r, u_r, w_r, e_r, p_r, &s);
    } else if (s_r < xt) {
        s.rho = rho_r;
        s.u = u_r;
        s.w = w_r;
        s.e = e_r;
    } else {
        return -1;
    }
    out->rho = s.rho;
    out->u = s.u * cos_t - s.w * sin_t;
    out->w = s.u * sin_t + s.w * cos_t;
    out->e = s.e;
    out->u0 = u0;
    out->w0 = w0;
    const sph_real te = out->e / out->rho - R(0.5) * (out->u * out->u + out->w * out->w);
    sph_real c_a;
    eos_eval(run, out->rho, te, &out->p, &c_a);
    return 0;
}

#endif
