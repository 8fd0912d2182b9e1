/* The force sweep of the conservative Riemann formulation (SOLVER_SPEC.md
 * §4.13, §2.8), with repulsive boundaries and floating bodies:
 *  - fluid pairs exchange the fluxes of the interface state the Riemann
 *    solver gives (riemann_hllc.h): with g_i = 2 V_j grad_i W,
 *      d(V rho u)/dt_i -= (rho* u* (u* - u0) + p*, rho* w* (u* - u0)) . g_i  (z likewise)
 *      d(V rho)/dt_i   -= rho* (v* - v0) . g_i
 *      d(V E)/dt_i     -= E* (v* - v0) . g_i + p* v* . g_i
 *      dV/dt_i         -= V_j (v_i - v_j) . grad_i W
 *    and the laminar viscosity, the XSPH sums and the CSPH gradients of
 *    rho, rho u, rho w and E (for the next sweep's MUSCL reconstruction);
 *  - a fluid particle near a wall takes the wall force times its density;
 *    a body's particle takes the reaction times the fluid particle's mass;
 *  - with floating bodies, pairs of two boundary particles too: a body's
 *    particle is pushed by the particles of the walls and of the other
 *    bodies (their masses times the contact force, friction included:
 *    boundary/monaghan_body.h).
 * One scalar pair body in the legacy's statement order (the sweep's order
 * is the legacy's in legacy-exact builds: sweep.h). The sums are per unit
 * volume until the pass after the pairs multiplies them by V (the
 * legacy's `correct`) and adds gravity. */
#include "riemann.h"

#include "../boundary/monaghan_body.h"
#include "../kernel/kernel.h"
#include "../parallel.h"
#include "../shares.h"
#include "riemann_hllc.h"

struct riemann_ctx {
    sph_real visc_dt;
    int failed, fail_i, fail_j; /* a pair the Riemann solver found no state for */
};

/* the states of the pair (i, j) at their midpoint: the particles' own
 * (first order) or extrapolated along the last sweep's gradients, limited */
static inline void riemann_sides(const struct sph_run *run, int i, int j, sph_real drho,
                                 sph_real drhou, sph_real drhow, sph_real de,
                                 struct riemann_side *l, struct riemann_side *r)
{
    const struct sph_particles *p = &run->p;
    if (!run->par.tvd) {
        *l = (struct riemann_side){p->rho[i], p->u[i], p->w[i], p->etot[i]};
        *r = (struct riemann_side){p->rho[j], p->u[j], p->w[j], p->etot[j]};
        return;
    }
    const sph_pos x_av = R(0.5) * (p->x[i] + p->x[j]), z_av = R(0.5) * (p->z[i] + p->z[j]);
    const sph_pos dx_i = x_av - p->x[i], dz_i = z_av - p->z[i];
    const sph_pos dx_j = -(x_av - p->x[j]), dz_j = -(z_av - p->z[j]);
#define RIEMANN_EXTRAP(gx, gz, k, dx, dz) ((sph_real)(p->gx[k] * (dx) + p->gz[k] * (dz)))
    const sph_real du_i = RIEMANN_EXTRAP(go_mu_x, go_mu_z, i, dx_i, dz_i);
    const sph_real dw_i = RIEMANN_EXTRAP(go_mw_x, go_mw_z, i, dx_i, dz_i);
    const sph_real dr_i = RIEMANN_EXTRAP(go_rho_x, go_rho_z, i, dx_i, dz_i);
    const sph_real du_j = RIEMANN_EXTRAP(go_mu_x, go_mu_z, j, dx_j, dz_j);
    const sph_real dw_j = RIEMANN_EXTRAP(go_mw_x, go_mw_z, j, dx_j, dz_j);
    const sph_real dr_j = RIEMANN_EXTRAP(go_rho_x, go_rho_z, j, dx_j, dz_j);
    const sph_real de_i = RIEMANN_EXTRAP(go_e_x, go_e_z, i, dx_i, dz_i);
    const sph_real de_j = RIEMANN_EXTRAP(go_e_x, go_e_z, j, dx_j, dz_j);
#undef RIEMANN_EXTRAP
    const sph_real beta = run->par.beta_lim;
    sph_real lu_i, lu_j, lw_i, lw_j, le_i, le_j, lr_i, lr_j;
    riemann_limiter(beta, du_i, du_j, -drhou, &lu_i, &lu_j);
    riemann_limiter(beta, dw_i, dw_j, -drhow, &lw_i, &lw_j);
    riemann_limiter(beta, de_i, de_j, -de, &le_i, &le_j);
    riemann_limiter(beta, dr_i, dr_j, -drho, &lr_i, &lr_j);
    l->rho = p->rho[i] + lr_i;
    r->rho = p->rho[j] - lr_j;
    l->u = p->u[i] + lu_i / l->rho;
    l->w = p->w[i] + lw_i / l->rho;
    r->u = p->u[j] - lu_j / r->rho;
    r->w = p->w[j] - lw_j / r->rho;
    l->e = p->etot[i] + le_i;
    r->e = p->etot[j] - le_j;
}

/* the fluid pair (i, j) */
static inline void riemann_fluid_pair(struct sph_run *run, struct riemann_ctx *ctx, int i, int j,
                                      sph_pos drx, sph_pos drz, sph_real rr2, sph_real dux,
                                      sph_real duz, sph_real wab, sph_real frx, sph_real frz,
                                      sph_real one_over_rhobar)
{
    const struct sph_params *k = &run->par;
    struct sph_particles *p = &run->p;
    const sph_real drho = p->rho[i] - p->rho[j];
    const sph_real drhou = (p->vrhou[i] / p->pvol[i]) - (p->vrhou[j] / p->pvol[j]);
    const sph_real drhow = (p->vrhow[i] / p->pvol[i]) - (p->vrhow[j] / p->pvol[j]);
    const sph_real de = p->etot[i] - p->etot[j];
    const sph_real one_over_rad = R(1.0) / r_sqrt(rr2);
    const sph_real sin_t = (sph_real)(-drz * one_over_rad), cos_t = (sph_real)(-drx * one_over_rad);
    struct riemann_side l, r;
    riemann_sides(run, i, j, drho, drhou, drhow, de, &l, &r);
    struct riemann_star a;
    if (riemann_hllc(run, cos_t, sin_t, &l, &r, &a)) {
        if (!ctx->failed) {
            ctx->failed = 1;
            ctx->fail_i = i;
            ctx->fail_j = j;
        }
        return;
    }
    const sph_real fx1 = a.rho * a.u * (a.u - a.u0) + a.p, fx2 = a.rho * a.w * (a.u - a.u0);
    const sph_real fz1 = a.rho * a.u * (a.w - a.w0), fz2 = a.rho * a.w * (a.w - a.w0) + a.p;
    /* 2 V_other grad W, as each side sees it (one gradient: no correction) */
    const sph_real gx_j = p->pvol[j] * R(2.0) * frx, gz_j = p->pvol[j] * R(2.0) * frz;
    const sph_real gx_i = p->pvol[i] * R(2.0) * frx, gz_i = p->pvol[i] * R(2.0) * frz;
    p->ax[i] = p->ax[i] - (fx1 * gx_j + fx2 * gz_j);
    p->az[i] = p->az[i] - (fz1 * gx_j + fz2 * gz_j);
    p->ax[j] = p->ax[j] + (fx1 * gx_i + fx2 * gz_i);
    p->az[j] = p->az[j] + (fz1 * gx_i + fz2 * gz_i);

    /* the CSPH gradients: sum_j V_j (phi_j - phi_i) grad_i W */
    const sph_real fnx_i = p->pvol[j] * frx, fnz_i = p->pvol[j] * frz;
    const sph_real fnx_j = p->pvol[i] * frx, fnz_j = p->pvol[i] * frz;
    p->g_rho_x[i] = p->g_rho_x[i] - drho * fnx_i;
    p->g_rho_z[i] = p->g_rho_z[i] - drho * fnz_i;
    p->g_mu_x[i] = p->g_mu_x[i] - drhou * fnx_i;
    p->g_mu_z[i] = p->g_mu_z[i] - drhou * fnz_i;
    p->g_mw_x[i] = p->g_mw_x[i] - drhow * fnx_i;
    p->g_mw_z[i] = p->g_mw_z[i] - drhow * fnz_i;
    p->g_rho_x[j] = p->g_rho_x[j] - drho * fnx_j;
    p->g_rho_z[j] = p->g_rho_z[j] - drho * fnz_j;
    p->g_mu_x[j] = p->g_mu_x[j] - drhou * fnx_j;
    p->g_mu_z[j] = p->g_mu_z[j] - drhou * fnz_j;
    p->g_mw_x[j] = p->g_mw_x[j] - drhow * fnx_j;
    p->g_mw_z[j] = p->g_mw_z[j] - drhow * fnz_j;
    p->g_e_x[i] = p->g_e_x[i] - de * fnx_i;
    p->g_e_z[i] = p->g_e_z[i] - de * fnz_i;
    p->g_e_x[j] = p->g_e_x[j] - de * fnx_j;
    p->g_e_z[j] = p->g_e_z[j] - de * fnz_j;

    /* laminar viscosity (Lo & Shao 2002); r . grad W in position precision */
    const sph_pos rg = drx * frx + drz * frz;
    const sph_real temp =
        (sph_real)(R(2.0) * k->viscos_val * one_over_rhobar * (rg / (rr2 + k->eta2)));
    p->ax[i] = p->ax[i] + p->m[j] * temp * dux;
    p->az[i] = p->az[i] + p->m[j] * temp * duz;
    p->ax[j] = p->ax[j] - p->m[i] * temp * dux;
    p->az[j] = p->az[j] - p->m[i] * temp * duz;

    const sph_real d2a_i = (a.u - a.u0) * gx_i + (a.w - a.w0) * gz_i;
    const sph_real d2a_j = (a.u - a.u0) * gx_j + (a.w - a.w0) * gz_j;
    p->ar[i] = p->ar[i] - a.rho * d2a_j;
    p->ar[j] = p->ar[j] + a.rho * d2a_i;
    const sph_real d2 = dux * frx + duz * frz;
    p->avol[i] = p->avol[i] - d2 * p->pvol[j];
    p->avol[j] = p->avol[j] - d2 * p->pvol[i];
    p->ate[i] = p->ate[i] - (a.e * d2a_j + a.p * (a.u * gx_j + a.w * gz_j));
    p->ate[j] = p->ate[j] + (a.e * d2a_i + a.p * (a.u * gx_i + a.w * gz_i));

    /* XSPH */
    const sph_real xj = p->m[j] * wab * one_over_rhobar, xi = p->m[i] * wab * one_over_rhobar;
    p->ux[i] = p->ux[i] - dux * xj;
    p->wx[i] = p->wx[i] - duz * xj;
    p->ux[j] = p->ux[j] + dux * xi;
    p->wx[j] = p->wx[j] + duz * xi;
}

/* the wall force on fluid particle f from boundary particle b ((drx, drz)
 * = r_f - r_b), and its reaction on b where b belongs to a body */
static inline void riemann_wall_pair(struct sph_run *run, int f, int b, sph_pos drx, sph_pos drz,
                                     sph_real dux, sph_real duz)
{
    struct sph_particles *p = &run->p;
    const int bodies = run->bodies.n > 0;
    sph_real fx, fz;
    if (bodies) {
        monaghan_body_force(run, f, b, drx, drz, dux, duz, &fx, &fz);
    } else {
        struct monaghan_wall w;
        const struct sph_walls *s = &run->walls;
        const int kb = p->id[b];
        w = (struct monaghan_wall){s->xn[kb],     s->zn[kb],     s->xt[kb], s->zt[kb],
                                   s->d_prev[kb], s->d_next[kb], p->z[b],  p->u[b], p->w[b]};
        monaghan_force(&run->par, &w, drx, drz, dux, duz, p->cs[f], p->z[f], &fx, &fz);
    }
    p->ax[f] = p->ax[f] + fx * p->rho[f];
    p->az[f] = p->az[f] + fz * p->rho[f];
    if (bodies && run->bodies.of[p->id[b]] >= 0) {
        p->ax[b] = p->ax[b] - fx * p->vrho[f];
        p->az[b] = p->az[b] - fz * p->vrho[f];
    }
}

/* two boundary particles: a body's particle against a wall's or another
 * body's (drx, drz) = r_i - r_j */
static inline void riemann_contact_pair(struct sph_run *run, int i, int j, sph_pos drx,
                                        sph_pos drz, sph_real dux, sph_real duz)
{
    struct sph_particles *p = &run->p;
    const struct sph_bodies *bs = &run->bodies;
    const int bi = bs->of[p->id[i]], bj = bs->of[p->id[j]];
    sph_real fx, fz;
    if (bi >= 0) {
        if (bj >= 0) {
            if (bs->n > 1 && bi != bj) {
                monaghan_body_force(run, i, j, drx, drz, dux, duz, &fx, &fz);
                p->ax[i] = p->ax[i] + fx * p->m[j];
                p->az[i] = p->az[i] + fz * p->m[j];
                /* the legacy's reaction, with j's mass on both sides */
                p->ax[j] = p->ax[j] - fx * p->m[j];
                p->az[j] = p->az[j] - fz * p->m[j];
            }
        } else {
            monaghan_body_force(run, i, j, drx, drz, dux, duz, &fx, &fz);
            p->ax[i] = p->ax[i] + fx * p->m[j];
            p->az[i] = p->az[i] + fz * p->m[j];
        }
    } else if (bj >= 0) {
        monaghan_body_force(run, j, i, -drx, -drz, -dux, -duz, &fx, &fz);
        p->ax[j] = p->ax[j] + fx * p->m[i];
        p->az[j] = p->az[j] + fz * p->m[i];
    }
}

SPH_PAIR_FN void riemann_pair(struct sph_run *run, struct riemann_ctx *ctx, int i, int j,
                              sph_pos drx, sph_pos drz, sph_real rr2)
{
    const struct sph_params *k = &run->par;
    const struct sph_particles *p = &run->p;
    const int nb = k->nb;
    const sph_real dux = p->u[i] - p->u[j], duz = p->w[i] - p->w[j];
    sph_real wab, frx, frz;
    kernel_eval(k, SPH_OPT(run, kernel), rr2, drx, drz, &wab, &frx, &frz);
    const sph_real one_over_rhobar = R(2.0) / (p->rho[i] + p->rho[j]);
    const sph_real dot = (sph_real)(drx * dux + drz * duz);
    ctx->visc_dt = r_max(dot / (rr2 + k->eta2), ctx->visc_dt);
    if (i >= nb && j >= nb)
        riemann_fluid_pair(run, ctx, i, j, drx, drz, rr2, dux, duz, wab, frx, frz,
                           one_over_rhobar);
    else if (i >= nb)
        riemann_wall_pair(run, i, j, drx, drz, dux, duz);
    else if (j >= nb)
        riemann_wall_pair(run, j, i, -drx, -drz, -dux, -duz);
    else
        riemann_contact_pair(run, i, j, drx, drz, dux, duz);
}

/* Before the pairs, each thread on its share: the sums zeroed, the
 * gradients of the last sweep kept for the reconstruction */
static void riemann_before(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    size_t a, b;
    sph_share(&run->shares, 0, (size_t)run->par.nb, &a, &b);
    for (size_t i = a; i < b; i++)
        p->ax[i] = p->az[i] = p->ar[i] = p->avol[i] = p->ate[i] = R(0.0);
    sph_share(&run->shares, (size_t)run->par.nb, p->n, &a, &b);
    for (size_t i = a; i < b; i++) {
        p->ax[i] = p->az[i] = p->ar[i] = p->avol[i] = p->ate[i] = R(0.0);
        p->ux[i] = p->wx[i] = R(0.0);
#define RIEMANN_KEEP(f)                                                                           \
    p->go_##f[i] = p->g_##f[i];                                                                   \
    p->g_##f[i] = R(0.0);
        RIEMANN_KEEP(rho_x)
        RIEMANN_KEEP(rho_z)
        RIEMANN_KEEP(mu_x)
        RIEMANN_KEEP(mu_z)
        RIEMANN_KEEP(mw_x)
        RIEMANN_KEEP(mw_z)
        RIEMANN_KEEP(e_x)
        RIEMANN_KEEP(e_z)
#undef RIEMANN_KEEP
    }
    struct sph_bodies *bs = &run->bodies;
    if (bs->fric_x) {
        const size_t nbody = (size_t)(run->par.nb - bs->nbfm);
        sph_share(&run->shares, 0, nbody, &a, &b);
        for (size_t e = a; e < b; e++) {
            bs->fric_x[e] = bs->fric_z[e] = R(0.0);
            bs->fric_n[e] = 0;
        }
    }
}

/* After the pairs: the conserved quantities' rates, V times the sums,
 * gravity on the momentum of the particles in the domain (the legacy's
 * `correct`); the XSPH sums stay (rates.h: x' = u + eps sum) */
static void riemann_after(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
    size_t a, b;
    sph_share(&run->shares, (size_t)k->nb, p->n, &a, &b);
    for (size_t i = a; i < b; i++) {
        const sph_real v = p->pvol[i];
        p->avol[i] = v * p->avol[i];
        p->ar[i] = v * p->ar[i];
        p->ax[i] = v * p->ax[i] + p->vrho[i] * k->grx * (sph_real)p->flag[i];
        p->az[i] = v * p->az[i] + p->vrho[i] * k->grz * (sph_real)p->flag[i];
        p->ate[i] = v * p->ate[i];
    }
}

#define SWEEP_NAME riemann_sweep
#define SWEEP_PAIR(run, ctx, i, j, drx, drz, rr2) riemann_pair(run, ctx, i, j, drx, drz, rr2)
#define SWEEP_CTX_TYPE struct riemann_ctx
#define SWEEP_CTX_INIT(run, c) (*(c) = (struct riemann_ctx){R(0.0), 0, 0, 0})
#define SWEEP_CTX_MERGE(run, ctx, c)                                                              \
    do {                                                                                          \
        (ctx)->visc_dt = r_max((c)->visc_dt, (ctx)->visc_dt);                                     \
        if ((c)->failed && !(ctx)->failed)                                                        \
            *(ctx) = (struct riemann_ctx){(ctx)->visc_dt, 1, (c)->fail_i, (c)->fail_j};           \
    } while (0)
#define SWEEP_BEFORE(run) riemann_before(run)
#define SWEEP_AFTER(run) riemann_after(run)
#define SWEEP_BOUNDARY_PAIRS(run) ((run)->bodies.n > 0)
#include "../sweep.h"

enum sph_status riemann_forces(struct sph_run *run, struct sph_err *err)
{
    struct riemann_ctx ctx = {run->visc_dt, 0, 0, 0};
    struct sph_bodies *bs = &run->bodies;
    for (size_t b = 0; b < bs->n; b++) {
        bs->v[b].x_fric = bs->v[b].z_fric = R(0.0);
        bs->v[b].n_fric = 0;
    }
    riemann_sweep(run, &ctx);
    run->visc_dt = ctx.visc_dt;
#if !SPH_LEGACY_EXACT
    /* the friction of the bodies' particles summed per body, in case order */
    for (size_t b = 0; b < bs->n; b++) {
        struct sph_body *bd = &bs->v[b];
        for (int kk = bd->first - 1; kk < bd->last; kk++) {
            const int e = kk - bs->nbfm;
            bd->x_fric = bd->x_fric + bs->fric_x[e];
            bd->z_fric = bd->z_fric + bs->fric_z[e];
            bd->n_fric += bs->fric_n[e];
        }
    }
#endif
    if (ctx.failed) {
        const struct sph_particles *p = &run->p;
        const int i = ctx.fail_i, j = ctx.fail_j;
        return sph_fail(err, SPH_EFAIL,
                        "step %ld, t = %.9g s: the Riemann solver found no state for the pair of "
                        "particles %d and %d (rho %.9g and %.9g, p %.9g and %.9g): the run "
                        "diverged",
                        run->itime + 1, (double)run->time, p->id[i] + 1, p->id[j] + 1,
                        (double)p->rho[i], (double)p->rho[j], (double)p->p[i], (double)p->p[j]);
    }
    return SPH_OK;
}
