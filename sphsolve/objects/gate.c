#include "gate.h"

void gate_move(struct sph_run *run, struct sph_object *o)
{
    const struct sph_gate *g = &o->u.gate;
    if (!(run->time >= g->t_start))
        return;
    struct sph_particles *p = &run->p;
    for (int k = o->first; k <= o->last; k++) {
        size_t i = (size_t)p->slot[k - 1];
        p->x[i] = p->x[i] + g->vx * run->dt;
        sph_pos z = p->z[i] + g->vz * run->dt;
        p->z[i] = z <= run->zmax_ini ? z : run->zmax_ini;
        p->u[i] = g->vx;
        p->w[i] = g->vz;
    }
}
