/* The Riemann solver of the conservative formulation (riemann_hllc.h)
 * against the formulas it implements, for the Tait equation of state of a
 * water column (B = c0^2 rho0 / gamma, c = c0 (rho/rho0)^3):
 *  - a symmetric compression (u_L = U, u_R = -U): the star velocity is 0
 *    and the sound speed c* = c + (gamma - 1) U / 2, so the star pressure
 *    B (((c_star/c0)^(1/3))^gamma - 1) exceeds the sides' and both waves are
 *    shocks (whose speed factor stays 1 for Tait); the interface state
 *    rests (u = 0) at a pressure above p, with the HLLC star density;
 *  - the symmetric rarefaction (U < 0): the same formulas, p* below p;
 *  - an asymmetric pair: u* = (u_L + u_R)/2 + (c_L - c_R)/(gamma - 1);
 *  - the acoustic solver of the Morris equation of state:
 *    u* = (Z_L u_L + Z_R u_R + p_L - p_R)/(Z_L + Z_R) with Z = rho c;
 *  - the beta-minmod limiter's four cases: the limited slope for a
 *    positive and a non-positive right slope, each with and without the
 *    overshoot that halves the jump onto one side. */
#include "check.h"
#include "riemann/riemann_hllc.h"

static void setup(struct sph_run *run, int eos)
{
    memset(run, 0, sizeof *run);
    struct sph_params *k = &run->par;
    run->opt.eos = eos;
    k->rho0 = 1000;
    k->gamma = 7;
    k->i_gamma = 7;
    k->cs0 = 20;
    k->B = k->cs0 * k->cs0 * k->rho0 / k->gamma;
}

static double tait_p(const struct sph_run *run, double rho)
{
    const struct sph_params *k = &run->par;
    return (double)k->B * (pow(rho / (double)k->rho0, 7) - 1);
}

static void symmetric(double U)
{
    struct sph_run run;
    setup(&run, EOS_TAIT);
    const double rho = 1005, c0 = 20, c = c0 * pow(rho / 1000, 3);
    struct riemann_estimate x;
    riemann_estimate(&run, (sph_real)rho, (sph_real)U, 0, 0, (sph_real)rho, (sph_real)-U, 0, 0,
                     &x);
    const double c_star = c + 0.25 * 6 * (2 * U);
    const double ratio = cbrt(c_star / c0);
    const double p_star = (double)run.par.B * (pow(ratio, 7) - 1);
    CHECK(fabs((double)x.u_star) < 1e-12);
    CHECK(fabs((double)x.c_l - c) < 1e-12 && fabs((double)x.c_r - c) < 1e-12);
    CHECK(fabs((double)x.p_l - tait_p(&run, rho)) < 1e-9 * fabs(tait_p(&run, rho)));
    CHECK(fabs((double)x.p_star - p_star) < 1e-9 * fabs(p_star));
    CHECK(fabs((double)x.rho_star - 1000 * ratio) < 1e-9);
    if (U > 0)
        CHECK(x.p_star > x.p_l);
    else
        CHECK(x.p_star < x.p_l);
    /* the interface state of the pair (i at the origin, j along +x): at
     * rest, at the star region's pressure side */
    struct riemann_side l = {(sph_real)rho, (sph_real)U, 0, 0, 0};
    struct riemann_side r = {(sph_real)rho, (sph_real)-U, 0, 0, 0};
    struct riemann_star s;
    CHECK(riemann_hllc(&run, 1, 0, &l, &r, &s) == 0);
    CHECK(fabs((double)s.u) < 1e-12 && fabs((double)s.w) < 1e-12);
    CHECK(fabs((double)s.u0) < 1e-12);
    if (U > 0)
        CHECK(s.p > x.p_l && s.rho > (sph_real)rho);
    else
        CHECK(s.p < x.p_l && s.rho < (sph_real)rho);
    /* the HLLC density of the left star side: rho (S_L - u_L)/(S_L - S*),
     * S* = 0, S_L = u_L - c q_L; q_L = 1 both ways: a rarefaction's, and
     * the Tait shock's factor applies only where rho* < rho, which its
     * estimate never gives with p* > p */
    const double q = 1;
    const double s_l = U - c * q;
    CHECK(fabs((double)s.rho - rho * (s_l - U) / s_l) < 1e-9 * rho);
}

int main(void)
{
    /* compression and rarefaction of the same strength */
    symmetric(0.5);
    symmetric(-0.5);

    /* an asymmetric pair: the velocity formula of the estimate */
    struct sph_run run;
    setup(&run, EOS_TAIT);
    struct riemann_estimate x;
    riemann_estimate(&run, 1010, 0.3, 0.1, 0, 995, -0.2, 0.05, 0, &x);
    const double cl = 20 * pow(1.010, 3), cr = 20 * pow(0.995, 3);
    CHECK(fabs((double)x.u_star - (0.05 + (cl - cr) / 6)) < 1e-12);

    /* Morris: the acoustic solver (p = c0^2 (rho - rho0), c = c0) */
    setup(&run, EOS_MORRIS);
    riemann_estimate(&run, 1002, 0.4, 0, 0, 998, -0.1, 0, 0, &x);
    {
        const double zl = 1002 * (double)x.c_l, zr = 998 * (double)x.c_r;
        const double us = (zl * 0.4 + zr * -0.1 + (double)x.p_l - (double)x.p_r) / (zl + zr);
        const double ps = ((double)x.p_r * zl + (double)x.p_l * zr - zl * zr * (-0.1 - 0.4)) / (zl + zr);
        CHECK(fabs((double)x.u_star - us) < 1e-12);
        CHECK(fabs((double)x.p_star - ps) < 1e-9 * fabs(ps) + 1e-9);
    }

    /* the limiter, beta = 1.5 */
    sph_real li, lj;
    /* dj > 0, no overshoot: max(0, min(b di, dj), min(di, b dj)) = min(1.5, 2) = 1.5 */
    riemann_limiter(1.5, 1.0, 2.0, 10.0, &li, &lj);
    CHECK(li == 1.5 && lj == 1.5);
    /* dj > 0, the limited slope beyond dphi: the larger side (j) takes dphi/2 */
    riemann_limiter(1.5, 1.0, 2.0, 0.4, &li, &lj);
    CHECK(li == 0 && lj == (sph_real)0.2);
    /* dj <= 0, no overshoot: min(0, max(b di, dj), max(di, b dj)) = max(-1.5, -2) = -1.5 */
    riemann_limiter(1.5, -1.0, -2.0, -10.0, &li, &lj);
    CHECK(li == -1.5 && lj == -1.5);
    /* dj <= 0 beyond dphi: the smaller side (j) takes dphi/2 */
    riemann_limiter(1.5, -1.0, -2.0, -0.4, &li, &lj);
    CHECK(li == 0 && lj == (sph_real)-0.2);
    /* opposite signs: no slope */
    riemann_limiter(1.5, -1.0, 2.0, 1.0, &li, &lj);
    CHECK(li == 0 && lj == 0);

    if (check_failures)
        fprintf(stderr, "%d check(s) failed\n", check_failures);
    return check_failures != 0;
}
