/* The equations of state against their formulas (SOLVER_SPEC.md §5):
 *  - ideal gas, gamma = 1.4, rho = 2, e = 3: p = (gamma - 1) rho e = 2.4,
 *    c = sqrt(gamma p / rho) = sqrt(1.68);
 *  - Morris, B = 1000, gamma = 7, rho0 = 1000: c0 = sqrt(7 x 1000 / 1000)
 *    = sqrt(7) (the default build; the legacy leaves c0 = 0), and at
 *    rho = 1001 p = c0^2 (rho - rho0) = 7, c = c0;
 *  - Tait at rho = 1001: p = B ((1.001)^7 - 1) = 7.0210350..., c =
 *    c0 (1.001)^3. */
#include "check.h"
#include "eos/eos.h"
#include "load.h"

int main(void)
{
    static struct sph_run run;
    struct sph_params *k = &run.par;
    sph_real p, c;

    run.opt.eos = EOS_IDEAL_GAS;
    k->gamma = R(1.4);
    eos_eval(&run, R(2.0), R(3.0), &p, &c);
    printf("ideal gas: p = %.12g, c = %.12g\n", (double)p, (double)c);
    CHECK_NEAR(p, 2.4, 1e-12);
    CHECK_NEAR(c, sqrt(1.68), 1e-12);
    eos_eval(&run, R(2.0), R(0.0), &p, &c); /* cold: no pressure */
    CHECK_NEAR(p, 0.0, 0);

    run.opt.eos = EOS_MORRIS;
    k->B = 1000;
    k->gamma = 7;
    k->rho0 = 1000;
    k->h = R(0.01);
    run.opt.kernel = KERNEL_CUBIC;
    params_derive(&run);
    printf("Morris: c0 = %.12g\n", (double)k->cs0);
    CHECK_NEAR(k->cs0, sqrt(7.0), 1e-12);
    eos_eval(&run, R(1001.0), R(0.0), &p, &c);
    CHECK_NEAR(p, 7.0, 1e-9);
    CHECK_NEAR(c, sqrt(7.0), 1e-12);

    run.opt.eos = EOS_TAIT;
    params_derive(&run);
    eos_eval(&run, R(1001.0), R(0.0), &p, &c);
    printf("Tait: p = %.12g, c = %.12g\n", (double)p, (double)c);
    CHECK_NEAR(p, 1000 * (pow(1.001, 7) - 1), 1e-9);
    CHECK_NEAR(c, sqrt(7.0) * pow(1.001, 3), 1e-12);
    return check_summary("test_eos");
}
