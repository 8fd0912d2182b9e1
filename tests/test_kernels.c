/* Each kernel integrates to 1 over the plane (the Gaussian to 1 - e^-4,
 * since the pair search truncates it at 2h; Wendland to 0.99992, with the
 * legacy's truncated constants), and its gradient matches a central finite
 * difference of W. */
#include "check.h"
#include "kernel/kernel.h"

/* The Wendland gradient constant 2.7852 is 5 x 7/(4 pi) rounded, while W
 * uses 0.557 (7/(4 pi) truncated): the two disagree by 7e-5, a legacy
 * inconsistency the solver keeps. */
static const struct {
    int id;
    const char *name;
    double integral, tol, grad_tol;
} kernels[] = {
    {KERNEL_GAUSSIAN, "Gaussian", 0.98168436, 1e-5, 1e-6},
    {KERNEL_QUADRATIC, "quadratic", 1.0, 1e-5, 1e-6},
    {KERNEL_CUBIC, "cubic spline", 1.0, 1e-5, 1e-6},
    {KERNEL_WENDLAND, "Wendland", 0.557 / (7.0 / (4.0 * M_PI)), 1e-5, 1e-4},
};

static double w_at(const struct sph_params *k, int id, double x, double z)
{
    sph_real w, fx, fz;
    sph_real rr2 = (sph_real)(x * x + z * z);
    if (!(rr2 < k->fourh2))
        return 0;
    kernel_eval(k, id, rr2, x, z, &w, &fx, &fz);
    return w;
}

int main(void)
{
    for (size_t n = 0; n < sizeof kernels / sizeof kernels[0]; n++) {
        struct sph_params k = {0};
        k.h = R(0.037);
        k.h2 = k.h * k.h;
        k.one_over_h = R(1.0) / k.h;
        k.fourh2 = R(4.0) * k.h2;
        CHECK(kernel_init(&k, kernels[n].id, (sph_real)M_PI) == 0);
        /* radial integral 2 pi int_0^2h W(r) r dr, Simpson's rule */
        const int m = 20000;
        const double hstep = 2 * (double)k.h / m;
        double sum = 0;
        for (int i = 0; i <= m; i++) {
            double r = i * hstep, wgt = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
            sum += wgt * (r > 0 ? w_at(&k, kernels[n].id, r * 0.6, r * 0.8) * r : 0);
        }
        double integral = 2 * M_PI * sum * hstep / 3;
        printf("%-13s integral %.8f (want %.8f)\n", kernels[n].name, integral, kernels[n].integral);
        CHECK_NEAR(integral, kernels[n].integral, kernels[n].tol);
        /* the same on a particle lattice, as SPH sums it */
        const double dp = (double)k.h / 8;
        double lattice = w_at(&k, kernels[n].id, 0, 0) * 0 + (double)k.adh * dp * dp;
        for (int i = -20; i <= 20; i++)
            for (int j = -20; j <= 20; j++)
                if (i || j)
                    lattice += w_at(&k, kernels[n].id, i * dp, j * dp) * dp * dp;
        CHECK_NEAR(lattice, kernels[n].integral, 5e-3);
        /* W(0) used for self contributions */
        CHECK_NEAR((double)k.adh, w_at(&k, kernels[n].id, 1e-9, 0), 1e-6 * (double)k.adh);
        /* gradient against finite differences, away from r = 0 */
        const double e = 1e-7 * (double)k.h;
        double worst = 0;
        for (int t = 1; t < 200; t++) {
            double r = 1.95 * (double)k.h * t / 200, a = 0.37 * t;
            double x = r * cos(a), z = r * sin(a);
            sph_real w, fx, fz;
            kernel_eval(&k, kernels[n].id, (sph_real)(x * x + z * z), x, z, &w, &fx, &fz);
            double gx = (w_at(&k, kernels[n].id, x + e, z) - w_at(&k, kernels[n].id, x - e, z)) / (2 * e);
            double gz = (w_at(&k, kernels[n].id, x, z + e) - w_at(&k, kernels[n].id, x, z - e)) / (2 * e);
            double scale = (double)k.adh / (double)k.h;
            double d = fmax(fabs(gx - fx), fabs(gz - fz)) / scale;
            if (d > worst)
                worst = d;
        }
        printf("%-13s gradient: worst finite-difference mismatch %.2e of W(0)/h\n", kernels[n].name,
               worst);
        CHECK(worst < kernels[n].grad_tol);
        /* the kernel decreases with distance and vanishes at 2h */
        CHECK(w_at(&k, kernels[n].id, 0.5 * (double)k.h, 0) > w_at(&k, kernels[n].id, (double)k.h, 0));
        if (kernels[n].id != KERNEL_GAUSSIAN)
            CHECK_NEAR(w_at(&k, kernels[n].id, 1.999999 * (double)k.h, 0), 0.0, 1e-6 * (double)k.adh);
    }
    return check_summary("test_kernels");
}
