#include "paddle.h"

#include <stdlib.h>

#include "../boundary/normals.h"

/* piston: one component, or the blend of components ind and ind + 1 */
static void piston(struct sph_run *run, struct sph_paddle *d, int first, int last)
{
    struct sph_particles *p = &run->p;
    const sph_real t = run->time, pi = run->par.pi;
    /* the component index advances when t passes the mid-point between
     * the starts of the current component and the next (one per call; it
     * stops at the last, whose successor is the copy at nfreq + 1) */
    if (d->ind[0] < d->nfreq && t > (d->t_start[d->ind[0]] + d->t_start[d->ind[0] + 1]) * R(0.5)) {
        d->ind[0] = d->ind[0] + 1;
        d->ind[1] = d->ind[0] + 1;
    }
    if (d->nfreq > 1) {
        const int a = d->ind[0], b = d->ind[1];
        const sph_real ta = t - d->t_start[a], tb = t - d->t_start[b];
        const sph_real down = R(1.0) - r_tanh(ta), up = R(1.0) + r_tanh(ta);
        /* component 0 (before the first has begun) is still water: the
         * legacy divides 0 by its zero period there and moves the paddle
         * to NaN */
        sph_real xa = R(0.0), ua = R(0.0);
        if (a > 0) {
            const sph_real arg_a = R(2.0) * pi * ta / d->period[a];
            xa = d->amp[a] * down * r_sin(arg_a);
            ua = (d->amp[a] / d->period[a]) * down * r_cos(arg_a);
        }
        const sph_real arg_b = R(2.0) * pi * tb / d->period[b];
        const sph_real dx = R(0.5) * (xa + d->amp[b] * up * r_sin(arg_b));
        const sph_real u = R(0.5) * R(2.0) * pi * (ua + (d->amp[b] / d->period[b]) * up * r_cos(arg_b));
        for (int k = first; k <= last; k++) {
            const size_t i = (size_t)p->slot[k - 1];
            p->x[i] = d->x0[k - first] + dx;
            p->u[i] = u;
        }
    } else {
        const sph_real w = R(2.0) * pi / d->period[1];
        const sph_real dx = d->amp[1] * r_sin(w * t), u = w * d->amp[1] * r_cos(w * t);
        for (int k = first; k <= last; k++) {
            const size_t i = (size_t)p->slot[k - 1];
            p->x[i] = d->x0[k - first] + dx;
            p->u[i] = u;
        }
    }
}

static void flap(struct sph_run *run, const struct sph_paddle *d, int first, int last)
{
    struct sph_particles *p = &run->p;
    const sph_real t = run->time;
    const sph_real w = R(2.0) * run->par.pi / d->period[1];
    const sph_real c = r_cos(w * t), s = r_sin(w * t);
    for (int k = first; k <= last; k++) {
        const size_t i = (size_t)p->slot[k - 1];
        /* in position precision, then rounded, as the legacy's z_factor */
        const sph_real zf = (sph_real)(R(1.0) + (p->z[i] - d->swl) / (d->swl + d->flap_length));
        p->x[i] = d->x_centre + zf * R(0.5) * d->stroke * c;
        p->u[i] = -(w * zf * R(0.5) * d->stroke * s);
    }
}

static void table(struct sph_run *run, const struct sph_paddle *d, int first, int last)
{
    struct sph_particles *p = &run->p;
    const sph_real t = run->time;
    const sph_real *tt = d->motion_t, *xx = d->motion_x, *uu = d->motion_u;
    /* every row whose interval holds t (one, if the times increase) */
    for (size_t r = 1; r < d->motion_n; r++) {
        if (!(t > tt[r - 1] && t <= tt[r]))
            continue;
        const sph_real f = (t - tt[r - 1]) / (tt[r] - tt[r - 1]);
        const sph_real x = xx[r - 1] + f * (xx[r] - xx[r - 1]);
        const sph_real u = uu[r - 1] + f * (uu[r] - uu[r - 1]);
        for (int k = first; k <= last; k++) {
            const size_t i = (size_t)p->slot[k - 1];
            p->x[i] = x;
            p->u[i] = u;
        }
    }
}

void paddle_move(struct sph_run *run, struct sph_object *o)
{
    struct sph_paddle *d = &o->u.paddle;
    switch (d->type) {
    case 1:
        piston(run, d, o->first, o->last);
        break;
    case 2:
        flap(run, d, o->first, o->last);
        break;
    case 3:
        table(run, d, o->first, o->last);
        break;
    }
    if (SPH_OPT(run, boundary) == BOUNDARY_REPULSIVE)
        normals_update(run, (size_t)run->par.nbf, (size_t)run->par.nb);
}

void paddle_free(struct sph_object *o)
{
    struct sph_paddle *d = &o->u.paddle;
    free(d->amp);
    free(d->x0);
    free(d->motion_t);
    d->amp = d->period = d->t_start = NULL;
    d->x0 = NULL;
    d->motion_t = d->motion_x = d->motion_u = NULL;
}

sph_real paddle_grid_xmin(const struct sph_object *o, sph_real xmin)
{
    const struct sph_paddle *d = &o->u.paddle;
    if (d->type != 2)
        return xmin;
    const sph_real left = d->x_centre - R(1.5) * d->stroke;
    return left < xmin ? left : xmin;
}

struct sph_object_state paddle_state(struct sph_object *o)
{
    struct sph_paddle *d = &o->u.paddle;
    return (struct sph_object_state){d->ind, 2, d->x0, (size_t)(o->last - o->first + 1)};
}
