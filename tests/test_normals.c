/* Boundary normals (boundary/normals.c, SOLVER_SPEC.md §9.5) on walls
 * whose normals are known: a floor walked left to right (normal up), a
 * wall walked downwards (normal towards +x: the tangent turned +90
 * degrees), the ends of a wall (the missing neighbour mirrored), a corner
 * (the bisector), a circle walked anticlockwise (inward normals), a
 * particle alone (no normal), and the spacings. */
#include "boundary/normals.h"
#include "check.h"
#include "particles.h"

static struct sph_run run;

static void place(size_t n, const double *x, const double *z, const int *prev, const int *next)
{
    struct sph_err err;
    particles_free(&run.p);
    normals_free(&run);
    CHECK(particles_alloc(&run.p, n, &err) == SPH_OK);
    run.par.nb = (int)n;
    run.par.h = R(0.01);
    for (size_t i = 0; i < n; i++) {
        run.p.x[i] = x[i];
        run.p.z[i] = z[i];
    }
    CHECK(normals_init(&run, prev, next, &err) == SPH_OK);
}

int main(void)
{
    /* a floor of 4 particles, dx = 0.01, left to right */
    {
        const double x[] = {0, 0.01, 0.02, 0.03}, z[] = {0, 0, 0, 0};
        const int prev[] = {0, 0, 1, 2}, next[] = {1, 2, 3, 3};
        place(4, x, z, prev, next);
        for (int i = 0; i < 4; i++) {
            CHECK_NEAR(run.walls.xn[i], 0, 1e-12);
            CHECK_NEAR(run.walls.zn[i], 1, 1e-6);
            CHECK_NEAR(run.walls.xt[i], 1, 1e-6);
            CHECK_NEAR(run.walls.zt[i], 0, 1e-12);
            CHECK_NEAR(run.walls.d_prev[i], 0.01, 1e-6); /* mirrored at the ends */
            CHECK_NEAR(run.walls.d_next[i], 0.01, 1e-6);
        }
    }
    /* a wall walked downwards: normal +x */
    {
        const double x[] = {0, 0, 0}, z[] = {0.02, 0.01, 0};
        const int prev[] = {0, 0, 1}, next[] = {1, 2, 2};
        place(3, x, z, prev, next);
        for (int i = 0; i < 3; i++) {
            CHECK_NEAR(run.walls.xn[i], 1, 1e-6);
            CHECK_NEAR(run.walls.zn[i], 0, 1e-12);
        }
    }
    /* the corner of a box: down the left wall, then along the floor; the
     * corner's normal is the bisector (1, 1)/sqrt(2) */
    {
        const double x[] = {0, 0, 0.01}, z[] = {0.01, 0, 0};
        const int prev[] = {0, 0, 1}, next[] = {1, 2, 2};
        place(3, x, z, prev, next);
        printf("corner normal (%.6f, %.6f)\n", (double)run.walls.xn[1], (double)run.walls.zn[1]);
        CHECK_NEAR(run.walls.xn[1], sqrt(0.5), 1e-6);
        CHECK_NEAR(run.walls.zn[1], sqrt(0.5), 1e-6);
    }
    /* a circle of 24 particles, radius 0.1, anticlockwise: inward normals */
    {
        enum { N = 24 };
        double x[N], z[N];
        int prev[N], next[N];
        for (int i = 0; i < N; i++) {
            x[i] = 0.1 * cos(2 * M_PI * i / N);
            z[i] = 0.1 * sin(2 * M_PI * i / N);
            prev[i] = (i + N - 1) % N;
            next[i] = (i + 1) % N;
        }
        place(N, x, z, prev, next);
        double worst = 0;
        for (int i = 0; i < N; i++) {
            const double ex = -cos(2 * M_PI * i / N), ez = -sin(2 * M_PI * i / N);
            worst = fmax(worst, hypot((double)run.walls.xn[i] - ex, (double)run.walls.zn[i] - ez));
            CHECK_NEAR(run.walls.d_prev[i], 2 * 0.1 * sin(M_PI / N), 1e-6);
        }
        printf("circle: largest normal error %.3g\n", worst);
        CHECK(worst < 1e-6);
    }
    /* a particle alone: no direction, no force */
    {
        const double x[] = {0.5}, z[] = {0.5};
        const int prev[] = {0}, next[] = {0};
        place(1, x, z, prev, next);
        CHECK_NEAR(run.walls.xn[0], 0, 0);
        CHECK_NEAR(run.walls.zn[0], 0, 0);
    }
    normals_free(&run);
    particles_free(&run.p);
    return check_summary("test_normals");
}
