/* The repulsive wall force (boundary/monaghan_force.h) against the formula
 * of Monaghan & Kos as SPHysics writes it (SOLVER_SPEC.md §4.7), evaluated
 * here independently in double: a horizontal wall (n = (0, 1), t = (1, 0))
 * with its boundary particle at z = 0.1 below a still-water level of 0.3,
 * the fluid particle at three distances from the wall (q = 0.125, 0.5,
 * 0.95), on the normal and offset along the wall, approaching and
 * receding; and zero where the force must vanish (q >= 1, behind the wall,
 * beyond the neighbour spacing). And the force's cosine (the default
 * build's polynomial) against the library's over [0, pi]. */
#include "boundary/monaghan_force.h"
#include "check.h"

static const double h = 0.01, c0 = 20, hswl = 0.3, beta = 1.5, g = 9.81, dp = 0.008;

/* the acceleration's normal component, from the formula */
static double expected(double psi, double xi, double un, double cs, double zb, double zf,
                       double ub)
{
    const double q = psi / (2 * h);
    if (!(q < 1 && psi > 0 && fabs(xi) < dp))
        return 0;
    const double app = un > 0 ? (0.01 * cs * cs / (beta * beta) - cs * un / beta) / h
                              : 0.01 * cs * cs / (beta * beta) / h;
    double epsz = fabs(1 - zb / hswl);
    const double dyn = ub * ub / (2 * g * hswl);
    epsz = epsz > 0.98 ? 1 : zf > hswl ? 0.02 + dyn : 0.02 + epsz + dyn;
    const double epsdyn = un > 0 ? 0 : fmin(1, 40 * fabs(un) / c0);
    return 0.5 * (1 + cos(M_PI * fabs(xi) / dp)) * app * (epsz + epsdyn) * (1 - q) / sqrt(q);
}

int main(void)
{
    struct sph_params k = {0};
    k.h = (sph_real)h;
    k.one_over_h = (sph_real)(1 / h);
    k.one_over_2h = (sph_real)(1 / (2 * h));
    k.one_over_beta_coef = (sph_real)(1 / beta);
    k.one_over_beta_coef2 = (sph_real)(1 / (beta * beta));
    k.h_swl = (sph_real)hswl;
    k.grz = (sph_real)-g;
    k.cs0 = (sph_real)c0;
    k.pi = (sph_real)M_PI;
    const struct monaghan_wall b = {0, 1, 1, 0, (sph_real)dp, (sph_real)dp, (sph_real)0.1, 0, 0};
    const double cs = 21;
    const struct {
        double psi, xi, un;
    } at[] = {
        {0.25 * h, 0, -0.1},          {1.0 * h, 0, -0.1},        {1.9 * h, 0, -0.1},
        {0.25 * h, 0.5 * dp, -0.1},   {1.0 * h, -0.3 * dp, 0.05}, {1.9 * h, 0.2 * dp, 0.2},
        {2.1 * h, 0, -0.1} /* q > 1 */, {-0.5 * h, 0, -0.1} /* behind */,
        {1.0 * h, 1.2 * dp, -0.1} /* past the neighbour */,
    };
    for (size_t n = 0; n < sizeof at / sizeof at[0]; n++) {
        sph_real fx, fz;
        const double zf = 0.1 + at[n].psi;
        monaghan_force(&k, &b, (sph_pos)at[n].xi, (sph_pos)at[n].psi, 0, (sph_real)at[n].un,
                       (sph_real)cs, (sph_pos)zf, &fx, &fz);
        const double want = expected(at[n].psi, at[n].xi, at[n].un, cs, 0.1, zf, 0);
        printf("psi = %5.2f h, xi = %5.2f dp, u_n = %5.2f: f = (%.6g, %.6g), formula %.6g\n",
               at[n].psi / h, at[n].xi / dp, at[n].un, (double)fx, (double)fz, want);
        CHECK_NEAR(fx, 0.0, 0);
        CHECK_NEAR(fz, want, 1e-5 * fabs(want) + 1e-9);
    }
    /* the force points along the normal of any wall: a wall at 45 degrees */
    const double s = sqrt(0.5);
    const struct monaghan_wall d = {(sph_real)-s, (sph_real)s, (sph_real)s,  (sph_real)s,
                                    (sph_real)dp, (sph_real)dp, (sph_real)0.1, 0, 0};
    sph_real fx, fz;
    monaghan_force(&k, &d, (sph_pos)(-s * h), (sph_pos)(s * h), 0, 0, (sph_real)cs,
                   (sph_pos)(0.1 + s * h), &fx, &fz);
    const double want = expected(h, 0, 0, cs, 0.1, 0.1 + s * h, 0);
    printf("45-degree wall: f = (%.6g, %.6g), |f| formula %.6g\n", (double)fx, (double)fz, want);
    CHECK_NEAR(fx, -s * want, 1e-5 * want);
    CHECK_NEAR(fz, s * want, 1e-5 * want);
    /* the cosine: 1e-15 in double (the series' remainder is 2e-18; the
     * rest is rounding), the library's own accuracy in single precision */
    const double ctol = sizeof(sph_real) == sizeof(double) ? 1e-15 : 2e-7;
    double worst = 0;
    for (int n = 0; n <= 1000; n++) {
        const double x = M_PI * n / 1000;
        const double e = fabs((double)monaghan_cos((sph_real)x) - cos((double)(sph_real)x));
        worst = e > worst ? e : worst;
    }
    printf("cosine on [0, pi]: largest deviation from the library %.3g\n", worst);
    CHECK_NEAR(worst, 0.0, ctol);
    return check_summary("test_monaghan");
}
