#include "wedge.h"

#include <stdlib.h>

void wedge_move(struct sph_run *run, struct sph_object *o)
{
    const struct sph_wedge *w = &o->u.wedge;
    const sph_real t = (sph_real)run->time, dt = run->dt;
    /* the interval (t_{r-1}, t_r] that holds t; none outside the table */
    size_t r = 1;
    while (r < w->n && !(t > w->t[r - 1] && t <= w->t[r]))
        r++;
    if (r >= w->n) {
        /* past the table it rests: the legacy leaves it the last step's
         * velocity, which the wall forces then see */
        if (!SPH_LEGACY_EXACT && w->n && t > w->t[w->n - 1])
            for (int k = o->first; k <= o->last; k++) {
                const size_t i = (size_t)run->p.slot[k - 1];
                run->p.u[i] = run->p.w[i] = R(0.0);
            }
        return;
    }
    const sph_real f = (t - w->t[r - 1]) / (w->t[r] - w->t[r - 1]);
    struct sph_particles *p = &run->p;
    for (int k = o->first; k <= o->last; k++) {
        const size_t i = (size_t)p->slot[k - 1], m = (size_t)(k - o->first);
        /* the old position in working precision (the legacy's are
         * implicit default reals: its wedge's w carries z's rounding) */
        const sph_pos x_old = (sph_real)p->x[i], z_old = (sph_real)p->z[i];
        /* the travel in working precision, the fall in position
         * precision, as the legacy forms them */
        const sph_pos x = (sph_real)w->x0[m] - w->x[r - 1] - f * (w->x[r] - w->x[r - 1]);
        p->x[i] = x;
        p->z[i] = w->z0[m] - (w->x0[m] - x) * (sph_pos)w->slope;
        p->u[i] = (sph_real)((p->x[i] - x_old) / (sph_pos)dt);
        p->w[i] = (sph_real)((p->z[i] - z_old) / (sph_pos)dt);
    }
}

void wedge_free(struct sph_object *o)
{
    struct sph_wedge *w = &o->u.wedge;
    free(w->t);
    free(w->x0);
    w->t = w->x = NULL;
    w->x0 = w->z0 = NULL;
}

struct sph_object_state wedge_state(struct sph_object *o)
{
    struct sph_wedge *w = &o->u.wedge;
    return (struct sph_object_state){NULL, 0, w->x0, 2 * (size_t)(o->last - o->first + 1)};
}
