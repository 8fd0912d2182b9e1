/* The rigid-body motion of floating bodies (objects/body.c) on problems
 * with closed forms:
 *  - a body under gravity alone (no force from its particles), moved by n
 *    half steps of dt/2: its velocity is n (dt/2) g and its centre, moved
 *    each half step by the velocity before it, has fallen
 *    (dt/2)^2 g n (n - 1)/2, both to rounding; its particles keep their
 *    offsets from the centre and take its velocity;
 *  - a spinning body without torque keeps its angular velocity exactly,
 *    and its particles move at U + Omega x r;
 *  - a uniform force on its particles adds F/M to the acceleration, and a
 *    couple (equal and opposite forces) turns it at T/I without moving
 *    its centre;
 *  - the errors: a mass or a moment of inertia that is not positive, and
 *    a body that leaves the domain, stop the run naming the body. */
#include "check.h"
#include "objects/body.h"
#include "particles.h"

/* four particles at the corners of a 0.2 x 0.1 box centred at (1, 0.5) */
static void setup(struct sph_run *run, float mass, float inertia, float u, float w, float om)
{
    memset(run, 0, sizeof *run);
    struct sph_err err;
    CHECK(particles_alloc(&run->p, 4, &err) == SPH_OK);
    struct sph_params *k = &run->par;
    k->np = k->nb = 4;
    k->nbf = 0;
    k->nstart = 5;
    k->grz = (sph_real)-9.81;
    run->opt.boundary = BOUNDARY_DYNAMIC; /* no walls to update */
    run->xmin_container = 0;
    run->xmax_container = 2;
    run->zmin_container = 0;
    const double xs[4] = {0.9, 1.1, 1.1, 0.9}, zs[4] = {0.45, 0.45, 0.55, 0.55};
    for (int i = 0; i < 4; i++) {
        run->p.x[i] = (sph_pos)xs[i];
        run->p.z[i] = (sph_pos)zs[i];
        run->p.m[i] = mass / 4;
        run->p.rho[i] = 1000;
    }
    struct sph_body_block b = {.number = 1, .mass = mass, .inertia = inertia, .xc_d = 1.0,
                               .zc_d = 0.5, .u = u, .w = w, .omega = om, .last = 4};
    struct sph_bodies_file f = {.flag = 1, .nbfm = 0, .n = 1, .bodies = &b};
    CHECK(bodies_init(run, &f, "Floating_Bodies.txt", &err) == SPH_OK);
    for (int i = 0; i < 4; i++) {
        const struct sph_body *bd = &run->bodies.v[0];
        run->p.u[i] = (sph_real)(bd->u + bd->om * run->bodies.zr[i]);
        run->p.w[i] = (sph_real)(bd->w - bd->om * run->bodies.xr[i]);
    }
}

static void teardown(struct sph_run *run)
{
    bodies_free(run);
    particles_free(&run->p);
}

int main(void)
{
    struct sph_run run;
    struct sph_err err;
    const sph_real dt2 = (sph_real)5e-5;

    /* free fall */
    setup(&run, 2.0f, 0.01f, 0, 0, 0);
    const int n = 4000;
    for (int s = 0; s < n; s++)
        CHECK(bodies_move(&run, dt2, &err) == SPH_OK);
    {
        const struct sph_body *bd = &run.bodies.v[0];
        const double g = 9.81, h = (double)dt2;
        const double w = -g * h * n, dz = -g * h * h * n * (n - 1) / 2.0;
        CHECK(fabs((double)bd->w - w) < 1e-12 * fabs(w));
        CHECK(fabs((double)bd->u) == 0 && bd->om == 0);
        CHECK(fabs((double)bd->zc - (0.5 + dz)) < 1e-12);
        CHECK((double)bd->xc == 1.0);
        for (int i = 0; i < 4; i++) {
            CHECK(fabs((double)run.p.w[i] - w) < 1e-12 * fabs(w));
            /* each particle fell as its centre did */
            const double z0 = i < 2 ? 0.45 : 0.55;
            CHECK(fabs((double)run.p.z[i] - (z0 + dz)) < 1e-12);
            CHECK(fabs((double)run.bodies.zr[i] - (z0 - 0.5)) < 1e-12);
        }
    }
    teardown(&run);

    /* spinning without torque, in zero gravity */
    setup(&run, 2.0f, 0.01f, 0.1f, 0, 3.0f);
    run.par.grz = 0;
    for (int s = 0; s < 100; s++)
        CHECK(bodies_move(&run, dt2, &err) == SPH_OK);
    {
        const struct sph_body *bd = &run.bodies.v[0];
        CHECK(bd->om == 3.0f && bd->u == 0.1f && bd->w == 0);
        CHECK(fabs((double)bd->xc - (1.0 + 100 * (double)dt2 * 0.1f)) < 1e-12);
        for (int i = 0; i < 4; i++) {
            const double u = 0.1f + 3.0 * (double)run.bodies.zr[i];
            const double w = -3.0 * (double)run.bodies.xr[i];
            CHECK(fabs((double)run.p.u[i] - u) < 1e-12 && fabs((double)run.p.w[i] - w) < 1e-12);
        }
    }
    teardown(&run);

    /* a uniform force and a couple, in zero gravity */
    setup(&run, 2.0f, 0.01f, 0, 0, 0);
    run.par.grz = 0;
    for (int i = 0; i < 4; i++) {
        run.p.ax[i] = 0.5;  /* 2 N along x in all */
        run.p.az[i] = i == 1 ? 1 : i == 0 ? -1 : 0; /* +1 at x = 1.1, -1 at x = 0.9: T = -0.2 */
    }
    CHECK(bodies_move(&run, dt2, &err) == SPH_OK);
    {
        const struct sph_body *bd = &run.bodies.v[0];
        /* T = sum (z - zc) fx - (x - xc) fz: the x forces' moments cancel */
        const double torque = -(0.1 * 1) - (-0.1 * -1);
        CHECK(fabs((double)bd->udot - 1.0) < 1e-12);
        CHECK(fabs((double)bd->wdot) < 1e-12);
        CHECK(fabs((double)bd->omdot - torque / 0.01f) < 1e-9);
        CHECK(fabs((double)bd->om - (double)dt2 * torque / 0.01f) < 1e-12);
        CHECK(bd->xc == 1.0 && bd->zc == 0.5); /* the old (zero) velocity moved it */
    }
    teardown(&run);

    /* errors */
    memset(&run, 0, sizeof run);
    CHECK(particles_alloc(&run.p, 4, &err) == SPH_OK);
    run.par.np = run.par.nb = 4;
    {
        struct sph_body_block b = {.number = 1, .mass = -1, .inertia = 0.01f, .last = 4};
        struct sph_bodies_file f = {.flag = 1, .nbfm = 0, .n = 1, .bodies = &b};
        CHECK(bodies_init(&run, &f, "Floating_Bodies.txt", &err) == SPH_EFAIL);
        CHECK(strstr(err.msg, "floating body 1") && strstr(err.msg, "bigMass") &&
              strstr(err.msg, "'-1'"));
        b.mass = 1;
        b.inertia = 0;
        CHECK(bodies_init(&run, &f, "Floating_Bodies.txt", &err) == SPH_EFAIL);
        CHECK(strstr(err.msg, "bigInertiaYY") && strstr(err.msg, "'0'"));
        b.inertia = 1;
        b.last = 3;
        CHECK(bodies_init(&run, &f, "Floating_Bodies.txt", &err) == SPH_EINPUT);
        CHECK(strstr(err.msg, "end at 3") != NULL);
    }
    particles_free(&run.p);
    setup(&run, 2.0f, 0.01f, 0, 0, 0);
    run.bodies.v[0].u = 50; /* out of the 2 m container within a few steps */
    enum sph_status st = SPH_OK;
    for (int s = 0; s < 1000 && !st; s++)
        st = bodies_move(&run, (sph_real)0.01, &err);
    CHECK(st == SPH_EFAIL && strstr(err.msg, "floating body 1 left the domain"));
    teardown(&run);

    if (check_failures)
        fprintf(stderr, "%d check(s) failed\n", check_failures);
    return check_failures != 0;
}
