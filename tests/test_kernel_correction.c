/* The KC kernel correction's normalisation (kernel_correction/
 * kernel_correction_kc.c) on a perturbed lattice (particles moved by up to
 * 0.2 spacing, densities by up to 0.2 %): each fluid particle's factor is
 * 1 / S_i, S_i = V_i W(0) + sum_j V_j W_ij over its fluid neighbours, as a
 * brute-force loop over all particles gives it (to 1e-12), so the corrected
 * kernel V_j W_ij / S_i sums to exactly 1 and reproduces a constant field;
 * boundary particles keep 1. For three kernels. */
#include "kernel/kernel.h"
#include "kernel_correction/kernel_correction_kc.h"
#include "lattice.h"

int main(void)
{
    static struct sph_run run;
    struct sph_err err;
    const int kernels[] = {KERNEL_CUBIC, KERNEL_WENDLAND, KERNEL_QUADRATIC};
    for (int k = 0; k < 3; k++) {
        lattice_setup(&run, kernels[k], KERNEL_CORRECTION_KC, 0.2, &err);
        CHECK(run.p.kc_scale != NULL);
        kernel_correction_kc(&run);
        const struct sph_particles *p = &run.p;
        double worst = 0, smin = 1e30, smax = 0;
        int bad_boundary = 0;
        for (size_t i = 0; i < p->n; i++) {
            if (p->id[i] < run.par.nb) {
                bad_boundary += p->kc_scale[i] != R(1.0);
                continue;
            }
            double s = (double)run.par.adh * (double)p->pvol[i];
            for (size_t j = 0; j < p->n; j++) {
                if (j == i || p->id[j] < run.par.nb)
                    continue;
                const sph_pos drx = p->x[i] - p->x[j], drz = p->z[i] - p->z[j];
                const sph_real rr2 = (sph_real)(drx * drx + drz * drz);
                if (!(rr2 < run.par.fourh2) || !(rr2 > R(1e-18)))
                    continue;
                sph_real w, fx, fz;
                kernel_eval(&run.par, kernels[k], rr2, drx, drz, &w, &fx, &fz);
                s += (double)w * (double)p->pvol[j];
            }
            worst = fmax(worst, fabs((double)p->kc_scale[i] * s - 1.0));
            smin = fmin(smin, s);
            smax = fmax(smax, s);
        }
        printf("kernel %d: S from %.6f to %.6f over the fluid; |scale x S - 1| at most %.2e\n",
               kernels[k], smin, smax, worst);
        CHECK(worst < 1e-12);
        CHECK_INT(bad_boundary, 0);
        CHECK(smin < 0.7 && smax > 0.9); /* the edges are short of neighbours */
        cells_free(&run.cells);
        particles_free(&run.p);
    }
    return check_summary("test_kernel_correction");
}
