/* Each integrator on problems with known solutions, its rates supplied
 * through the rate hook (run->rates_hook) instead of the SPH sweep:
 *  - free fall under gravity (the rate of w is g): every second-order
 *    scheme integrates it exactly, so x, z and w match the closed form to
 *    rounding;
 *  - a harmonic oscillator a = -omega^2 x over one period: the error after
 *    a period falls by about 4 when dt halves (second order), and the
 *    symplectic scheme keeps the energy bounded;
 *  - a density decaying as drho/dt = -k rho: the symplectic scheme's
 *    rho_0 (2 - e dt)/(2 + e dt) per step, the predictor-corrector's
 *    second-order estimate.
 * Verlet and Beeman carry a history (the state, or the rates, of the step
 * before); the tests give them the exact one at t = -dt, as a started
 * integration has it (the legacy starts them from the initial state, or
 * zero rates, an error of order dt in the first step). */
#include "check.h"
#include "integrator/integrator.h"
#include "particles.h"

static sph_real omega2 = 0; /* the oscillator's omega^2 (0: free fall) */
static sph_real decay = 0;  /* the density's decay rate k */

static enum sph_status oscillator_rates(struct sph_run *run, struct sph_err *err)
{
    (void)err;
    struct sph_particles *p = &run->p;
    for (size_t i = 0; i < p->n; i++) {
        p->ax[i] = -omega2 * (sph_real)p->x[i];
        p->az[i] = -omega2 * (sph_real)p->z[i];
        p->ar[i] = -decay * p->rho[i];
        p->ate[i] = 0;
        p->ux[i] = p->wx[i] = 0;
    }
    return SPH_OK;
}

static void setup(struct sph_run *run, int integrator, sph_real g, sph_real dt)
{
    struct sph_err err;
    CHECK(particles_alloc(&run->p, 1, &err) == SPH_OK);
    run->opt.integrator = integrator;
    run->opt.verlet_period = 1000000; /* no Euler step: the plain leapfrog */
    CHECK(particles_alloc_options(run, &err) == SPH_OK);
    struct sph_params *k = &run->par;
    k->np = 1;
    k->nb = k->nbf = 0;
    k->nstart = 1;
    k->grz = g;
    k->rho0 = 1000;
    k->B = 1;
    k->i_gamma = 7;
    run->opt.integrator = integrator;
    run->opt.boundary = BOUNDARY_DYNAMIC;
    run->opt.dbc_period = 1;
    run->dt = run->ddt_p = run->ddt_c = dt;
    run->rates_hook = oscillator_rates;
    struct sph_particles *p = &run->p;
    p->x[0] = 1;
    p->z[0] = 0;
    p->u[0] = 0;
    p->w[0] = 0;
    p->rho[0] = 1000;
    p->m[0] = 1;
    p->flag[0] = 1;
    p->id[0] = p->slot[0] = 0;
    /* the exact history at t = -dt: x = cos(w t), z = g t^2/2, rho = rho_0 e^(-k t) */
    const double w = sqrt((double)omega2), h = (double)dt;
    const double u1 = omega2 > 0 ? w * sin(w * h) : 0, w1 = -(double)g * h;
    const double a1 = -(double)omega2 * cos(w * h), rho1 = 1000 * exp((double)decay * h);
    if (p->u_prev) {
        p->u_prev[0] = (sph_real)u1;
        p->w_prev[0] = (sph_real)w1;
        p->rho_prev[0] = (sph_real)rho1;
    }
    if (p->du_o) {
        p->du_o[0] = (sph_real)a1;
        p->dw_o[0] = g;
        p->drho_o[0] = (sph_real)(-(double)decay * rho1);
    }
}

/* runs steps of dt to time t; returns 0 on success */
static int run_to(struct sph_run *run, double t)
{
    struct sph_err err;
    long steps = lround(t / (double)run->dt);
    for (long s = 0; s < steps; s++) {
        if (integrator_step(run, &err) != SPH_OK) {
            fprintf(stderr, "step %ld: %s\n", s, err.msg);
            return 1;
        }
        run->time = run->time + run->dt;
    }
    return 0;
}

/* the order each must show on the oscillator (Beeman's velocity is the
 * third-order Adams-Moulton corrector, given the exact history) */
static const struct {
    int id;
    const char *name;
    double order;
} integrators[] = {
    {INTEGRATOR_PREDICTOR_CORRECTOR, "predictor-corrector", 2},
    {INTEGRATOR_SYMPLECTIC, "symplectic", 2},
    {INTEGRATOR_VERLET, "Verlet", 2},
    {INTEGRATOR_BEEMAN, "Beeman", 3},
};

int main(void)
{
    for (size_t n = 0; n < sizeof integrators / sizeof integrators[0]; n++) {
        const int id = integrators[n].id;
        printf("%s\n", integrators[n].name);

        /* free fall: z = -g t^2 / 2, w = -g t, exactly for a 2nd-order scheme */
        static struct sph_run fall;
        fall = (struct sph_run){0};
        omega2 = 0;
        decay = 0;
        setup(&fall, id, R(-9.81), R(1e-3));
        CHECK(run_to(&fall, 0.5) == 0);
        const double t = (double)fall.time;
        printf("  free fall to t = %.6f: z = %.12g (exact %.12g), w = %.12g (exact %.12g)\n", t,
               (double)fall.p.z[0], -0.5 * 9.81 * t * t, (double)fall.p.w[0], -9.81 * t);
        CHECK_NEAR(fall.p.z[0], -0.5 * 9.81 * t * t, 1e-9);
        CHECK_NEAR(fall.p.w[0], -9.81 * t, 1e-9);
        CHECK_NEAR(fall.p.x[0], 1.0, 0);
        particles_free(&fall.p);

        /* the oscillator over one period, at dt and dt/2 */
        double errs[2];
        for (int r = 0; r < 2; r++) {
            static struct sph_run osc;
            osc = (struct sph_run){0};
            omega2 = 4 * M_PI * M_PI; /* period 1 */
            const sph_real dt = r == 0 ? R(0.01) : R(0.005);
            setup(&osc, id, 0, dt);
            CHECK(run_to(&osc, 1.0) == 0);
            const double ex = (double)osc.p.x[0] - 1.0, eu = (double)osc.p.u[0];
            errs[r] = sqrt(ex * ex + eu * eu / (double)omega2);
            const double e = 0.5 * (double)(osc.p.u[0] * osc.p.u[0]) +
                             0.5 * (double)omega2 * (double)(osc.p.x[0] * osc.p.x[0]);
            printf("  oscillator dt = %g: error after a period %.3e, energy %.6f (start %.6f)\n",
                   (double)dt, errs[r], e, 0.5 * (double)omega2);
            CHECK(errs[r] < 0.05);
            if (id == INTEGRATOR_SYMPLECTIC) /* bounded energy error */
                CHECK_NEAR(e, 0.5 * (double)omega2, 2e-3 * (double)omega2);
            particles_free(&osc.p);
        }
        const double order = log2(errs[0] / errs[1]);
        printf("  observed order %.2f\n", order);
        CHECK(fabs(order - integrators[n].order) < 0.25);

        /* density decay drho/dt = -k rho over 0.1 s */
        static struct sph_run dec;
        dec = (struct sph_run){0};
        omega2 = 0;
        decay = 2;
        setup(&dec, id, 0, R(1e-3));
        CHECK(run_to(&dec, 0.1) == 0);
        const double want = 1000 * exp(-2 * (double)dec.time);
        printf("  density decay: rho = %.9g (exact %.9g)\n", (double)dec.p.rho[0], want);
        CHECK_NEAR(dec.p.rho[0], want, 5e-4); /* (k dt)^2 per step, 100 steps */
        particles_free(&dec.p);
    }
    return check_failures != 0;
}
