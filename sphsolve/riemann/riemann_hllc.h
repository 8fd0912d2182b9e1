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
 * legacy-exact build the last bits are the legacy's. The choices are
 * selects, not branches (both sides of a choice computed, one kept: the
 * kept value's bits are the same), so that the sweep's batches run the
 * solver vectorised over their pairs (riemann_sweep.c); the functions
 * named _x take the options as a struct riemann_flavour, which the
 * batches pass as constants. */
#ifndef SPH_RIEMANN_HLLC_H
#define SPH_RIEMANN_HLLC_H

#include "../eos/eos.h"
#include "../run.h"

/* a side's state: density, velocity and total energy per volume
 * E = rho (e + |u|^2/2) (the conservative formulation), or the thermal
 * energy e (te: the non-conservative one, which forms E in the pair's
 * frame) */
struct riemann_side {
    sph_real rho, u, w, e, te;
};

/* the interface state: density, velocity, pressure, total energy per
 * volume and thermal energy, and u0 = the mean of the two sides'
 * velocities */
struct riemann_star {
    sph_real rho, u, w, p, e, te, u0, w0;
};

/* The options of the solver: the equation of state, fast (riemann_cbrt),
 * the Tait exponent gamma (the run's, or the same as a constant) and the
 * formulation (conservative: 1, iRiemannSolver = 1; 0: 2) */
struct riemann_flavour {
    int eos, fast, gamma, conservative;
};

/* p and c of a state */
SPH_PAIR_FN void riemann_eos(const struct sph_params *k, const struct riemann_flavour f,
                             sph_real rho, sph_real te, sph_real *p, sph_real *c)
{
    if (f.eos == EOS_TAIT)
        eos_tait_n(k, f.gamma, rho, p, c);
    else
        eos_eval_of(k, f.eos, rho, te, p, c);
}

/* The beta-minmod limiter of one field (Toro 2001, p. 208): di, dj the
 * two sides' extrapolations to the midpoint, dphi = phi_j - phi_i. Both
 * sides take the limited value L; where L overshoots dphi (beyond it in
 * the direction of dj's sign), the side with the larger extrapolation
 * (smaller, for dj <= 0) takes half of dphi and the other none. */
SPH_PAIR_FN void riemann_limiter(sph_real beta, sph_real di, sph_real dj, sph_real dphi,
                                 sph_real *li, sph_real *lj)
{
    /* dj > 0: max(0, min(beta di, dj), min(di, beta dj)), the first of
     * equals kept */
    const sph_real pa = r_min(beta * di, dj), pb = r_min(di, beta * dj);
    sph_real lp = R(0.0);
    lp = pa > lp ? pa : lp;
    lp = pb > lp ? pb : lp;
    /* dj <= 0: min(0, max(beta di, dj), max(di, beta dj)) */
    const sph_real na = r_max(beta * di, dj), nb = r_max(di, beta * dj);
    sph_real ln = R(0.0);
    ln = na < ln ? na : ln;
    ln = nb < ln ? nb : ln;
    const int pos = dj > R(0.0);
    const sph_real l = pos ? lp : ln;
    /* the overshoot, and the side that takes it (comparisons combined
     * bitwise: selects, not branches, in a vectorised loop) */
    const int over = ((pos & (l > dphi)) | (!pos & (l < dphi))) & (r_fabs(l) > R(0.0));
    const int i_side = (pos & (di > dj)) | (!pos & (di < dj));
    const sph_real half = dphi * R(0.5), none = dphi * R(0.0);
    const sph_real li_over = i_side ? half : none, lj_over = i_side ? none : half;
    *li = over ? li_over : l;
    *lj = over ? lj_over : l;
}

/* c^(1/3) for the Tait star state, c = c_star / c0 near 1. The legacy-exact
 * build takes pow; the default build the Newton iteration for c^(-1/3),
 * z <- z (4 - c z^3)/3 (no division), from the line through 1, five
 * times (enough to converge from anywhere in [1/2, 2]), times c z^2:
 * within a few units in the last place of pow. *slow is set where c lies
 * outside [1/2, 2] (or is not a number): the caller then takes pow. */
SPH_PAIR_FN sph_real riemann_cbrt(sph_real c, const int fast, int *slow)
{
    if (!fast)
        return r_pow(c, R(1.0) / R(3.0));
    *slow |= !((c >= R(0.5)) & (c <= R(2.0)));
    sph_real z = (R(4.0) - c) * (R(1.0) / R(3.0));
    for (int it = 0; it < 5; it++)
        z = z * (R(4.0) - c * (z * z * z)) * (R(1.0) / R(3.0));
    return c * (z * z);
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
SPH_PAIR_FN sph_real riemann_shock_q(const struct sph_run *run, const struct riemann_flavour f, sph_real rho,
                                     sph_real p, sph_real c, sph_real p_star, sph_real rho_star)
{
    const struct sph_params *k = &run->par;
    /* not p_star < p, and p_star > p: false for a NaN */
    const int shock = p_star > p;
    if (f.eos == EOS_IDEAL_GAS) {
        if (!shock)
            return R(1.0);
        const sph_real rho_s = rho * r_pow(p_star / p, R(1.0) / k->gamma);
        return r_sqrt(((p - p_star) / ((rho / rho_s) - R(1.))) / (k->gamma * p));
    }
    const sph_real d = rho - rho_star;
#if SPH_LEGACY_EXACT
    const sph_real q = r_sqrt((rho_star / rho) * (p_star - p) / d) / c;
#else
    /* the same quantity with one division */
    const sph_real q = r_sqrt((rho_star * (p_star - p)) / (rho * d * (c * c)));
#endif
    return (shock & (d > R(0.0))) ? q : R(1.0);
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
#if SPH_LEGACY_EXACT
    o->u = rho_u / o->rho;
    o->w = rho_w / o->rho;
#else
    /* (s_star q)/q and (w q)/q: the default build takes them exactly */
    (void)rho_u;
    (void)rho_w;
    o->u = s_star;
    o->w = w;
#endif
}

/* the star region's estimate from the two sides' states in the pair's
 * frame (u normal, w tangential): the sides' pressures and sound speeds,
 * and the star velocity, pressure and density (Tait: the two-rarefaction
 * estimate in sound speeds, rho_star/rho0 = (c_star/c0)^(1/3); Morris and the
 * ideal gas: the acoustic solver). slow: riemann_cbrt's. */
struct riemann_estimate {
    sph_real p_l, c_l, p_r, c_r, u_star, p_star, rho_star;
    int slow;
};

/* e_l, e_r: the total energies; te_l, te_r: the thermal energies of the
 * non-conservative formulation (the conservative forms them from e) */
SPH_PAIR_FN void riemann_estimate_x(const struct sph_run *run, const struct riemann_flavour f,
                                    sph_real rho_l, sph_real u_l, sph_real w_l, sph_real e_l,
                                    sph_real te_l_nc, sph_real rho_r, sph_real u_r, sph_real w_r,
                                    sph_real e_r, sph_real te_r_nc, struct riemann_estimate *x)
{
    const struct sph_params *k = &run->par;
    x->rho_star = R(0.0);
    x->slow = 0;
    if (f.eos != EOS_IDEAL_GAS) {
        /* (Tait and Morris read no energy) */
        riemann_eos(k, f, rho_l, f.conservative ? e_l : te_l_nc, &x->p_l, &x->c_l);
        riemann_eos(k, f, rho_r, f.conservative ? e_r : te_r_nc, &x->p_r, &x->c_r);
        if (f.eos == EOS_TAIT) {
            x->u_star = R(0.5) * (u_l + u_r) + (x->c_l - x->c_r) / (k->gamma - R(1.));
            const sph_real c_star =
                R(0.5) * (x->c_l + x->c_r) + R(0.25) * (k->gamma - R(1.)) * (u_l - u_r);
            const sph_real ratio = riemann_cbrt(c_star / k->cs0, f.fast, &x->slow);
            x->rho_star = ratio * k->rho0;
            x->p_star = k->B * (powi_legacy(ratio, f.gamma) - R(1.));
        } else {
            riemann_acoustic(rho_l, u_l, x->p_l, x->c_l, rho_r, u_r, x->p_r, x->c_r, &x->u_star,
                             &x->p_star);
            x->rho_star = ((x->p_star - R(0.0)) / (k->cs0 * k->cs0)) + k->rho0;
        }
    } else {
        const sph_real te_l =
            f.conservative ? e_l / rho_l - R(0.5) * (u_l * u_l + w_l * w_l) : te_l_nc;
        const sph_real te_r =
            f.conservative ? e_r / rho_r - R(0.5) * (u_r * u_r + w_r * w_r) : te_r_nc;
        riemann_eos(k, f, rho_l, te_l, &x->p_l, &x->c_l);
        riemann_eos(k, f, rho_r, te_r, &x->p_r, &x->c_r);
        riemann_acoustic(rho_l, u_l, x->p_l, x->c_l, rho_r, u_r, x->p_r, x->c_r, &x->u_star,
                         &x->p_star);
    }
}

/* the run's equation of state, the cube root of pow */
SPH_PAIR_FN void riemann_estimate(const struct sph_run *run, sph_real rho_l, sph_real u_l,
                                  sph_real w_l, sph_real e_l, sph_real rho_r, sph_real u_r,
                                  sph_real w_r, sph_real e_r, struct riemann_estimate *x)
{
    const struct riemann_flavour f = {SPH_OPT(run, eos), 0, run->par.i_gamma, 1};
    riemann_estimate_x(run, f, rho_l, u_l, w_l, e_l, R(0.0), rho_r, u_r, w_r, e_r, R(0.0), x);
}

/* what riemann_hllc_x returns: bits */
enum { RIEMANN_NO_STATE = 1, RIEMANN_SLOW = 2 };

/* The interface state of the pair: l and r the two sides' states (already
 * reconstructed), (cos_t, sin_t) the unit vector from i to j, f the
 * options. Returns 0; RIEMANN_NO_STATE where no region of
 * the fan holds the sampling speed (a NaN state: the legacy stops there);
 * RIEMANN_SLOW where the fast cube root was out of its range (the result
 * is then to be computed again with fast = 0). */
SPH_PAIR_FN int riemann_hllc_x(const struct sph_run *run, const struct riemann_flavour f,
                               sph_real cos_t, sph_real sin_t, const struct riemann_side *l,
                               const struct riemann_side *r, struct riemann_star *out)
{
    const sph_real u_l = l->u * cos_t + l->w * sin_t, w_l = -l->u * sin_t + l->w * cos_t;
    const sph_real u_r = r->u * cos_t + r->w * sin_t, w_r = -r->u * sin_t + r->w * cos_t;
    const sph_real rho_l = l->rho, rho_r = r->rho;
    /* the non-conservative formulation's total energies, in the pair's frame */
    const sph_real e_l =
        f.conservative ? l->e : rho_l * (l->te + R(0.5) * (u_l * u_l + w_l * w_l));
    const sph_real e_r =
        f.conservative ? r->e : rho_r * (r->te + R(0.5) * (u_r * u_r + w_r * w_r));
    const sph_real u0 = R(0.5) * (l->u + r->u), w0 = R(0.5) * (l->w + r->w);
    const sph_real u0_n = u0 * cos_t + w0 * sin_t;
    struct riemann_estimate x;
    riemann_estimate_x(run, f, rho_l, u_l, w_l, e_l, l->te, rho_r, u_r, w_r, e_r, r->te, &x);
    const sph_real p_l = x.p_l, c_l = x.c_l, p_r = x.p_r, c_r = x.c_r;
    const sph_real u_star = x.u_star, p_star = x.p_star, rho_star = x.rho_star;

    const sph_real s_l = u_l - c_l * riemann_shock_q(run, f, rho_l, p_l, c_l, p_star, rho_star);
    const sph_real s_r = u_r + c_r * riemann_shock_q(run, f, rho_r, p_r, c_r, p_star, rho_star);
    const sph_real s_star = u_star, xt = u0_n;
    /* the fan's four regions, the first that holds xt: the value of the
     * last region overridden by the earlier ones' (one select each, so
     * that the choice stays a select where the loop is vectorised) */
    struct riemann_star sl, sr;
    riemann_star_side(s_l, s_star, rho_l, u_l, w_l, e_l, p_l, &sl);
    riemann_star_side(s_r, s_star, rho_r, u_r, w_r, e_r, p_r, &sr);
    const int in_l = s_l > xt, in_sl = s_star >= xt, in_sr = s_r >= xt, in_r = s_r < xt;
    sph_real s_rho = rho_r, s_u = u_r, s_w = w_r, s_e = e_r;
#define RIEMANN_OVERRIDE(in, rho_, u_, w_, e_)                                                    \
    s_rho = (in) ? (rho_) : s_rho;                                                                \
    s_u = (in) ? (u_) : s_u;                                                                      \
    s_w = (in) ? (w_) : s_w;                                                                      \
    s_e = (in) ? (e_) : s_e;
    RIEMANN_OVERRIDE(in_sr, sr.rho, sr.u, sr.w, sr.e)
    RIEMANN_OVERRIDE(in_sl, sl.rho, sl.u, sl.w, sl.e)
    RIEMANN_OVERRIDE(in_l, rho_l, u_l, w_l, e_l)
#undef RIEMANN_OVERRIDE
    out->rho = s_rho;
    out->u = s_u * cos_t - s_w * sin_t;
    out->w = s_u * sin_t + s_w * cos_t;
    out->e = s_e;
    out->u0 = u0;
    out->w0 = w0;
    const sph_real te = out->e / out->rho - R(0.5) * (out->u * out->u + out->w * out->w);
    out->te = te;
    sph_real c_a;
    riemann_eos(&run->par, f, out->rho, te, &out->p, &c_a);
    return ((in_l | in_sl | in_sr | in_r) ? 0 : RIEMANN_NO_STATE) | (x.slow ? RIEMANN_SLOW : 0);
}

/* the run's equation of state, the cube root of pow; returns 0 or -1
 * (no state) */
SPH_PAIR_FN int riemann_hllc(const struct sph_run *run, sph_real cos_t, sph_real sin_t,
                             const struct riemann_side *l, const struct riemann_side *r,
                             struct riemann_star *out)
{
    const struct riemann_flavour f = {SPH_OPT(run, eos), 0, run->par.i_gamma,
                                      SPH_OPT(run, riemann) != RIEMANN_NONCONSERVATIVE};
    return riemann_hllc_x(run, f, cos_t, sin_t, l, r, out) ? -1 : 0;
}

#endif
