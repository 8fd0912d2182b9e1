#include "body.h"

#include <stdlib.h>
#include <string.h>

#include "../boundary/normals.h"

void bodies_free(struct sph_run *run)
{
    struct sph_bodies *b = &run->bodies;
    free(b->v);
    free(b->of);
    free(b->xr);
    free(b->zr);
    free(b->fric_x);
    free(b->fric_z);
    free(b->fric_n);
    memset(b, 0, sizeof *b);
}

enum sph_status bodies_init(struct sph_run *run, const struct sph_bodies_file *f,
                            const char *path, struct sph_err *err)
{
    struct sph_bodies *bs = &run->bodies;
    const struct sph_params *k = &run->par;
    const struct sph_particles *p = &run->p;
    const int nb = k->nb;
    bodies_free(run);
    bs->flag = f->flag;
    /* the legacy reads nbfm only where bodies follow (and writes it back) */
    bs->nbfm = f->flag == 1 ? f->nbfm : 0;
    if (f->flag != 1)
        return SPH_OK;
    if (f->nbfm < k->nbf || f->nbfm > nb)
        return sph_fail(err, SPH_EINPUT,
                        "%s:2: nbfm: expected the last prescribed boundary particle before the "
                        "bodies, between nbf = %d and nb = %d, got '%d'",
                        path, k->nbf, nb, f->nbfm);
    if (f->n == 0)
        return sph_fail(err, SPH_EINPUT, "%s: iopt_FloatingBodies = 1 but no body follows",
                        path);
    const size_t nbody = (size_t)(nb - f->nbfm);
    bs->v = calloc(f->n, sizeof *bs->v);
    bs->of = malloc((size_t)(nb > 0 ? nb : 1) * sizeof *bs->of);
    bs->xr = calloc(nbody ? nbody : 1, sizeof *bs->xr);
    bs->zr = calloc(nbody ? nbody : 1, sizeof *bs->zr);
    bs->fric_x = calloc(nbody ? nbody : 1, sizeof *bs->fric_x);
    bs->fric_z = calloc(nbody ? nbody : 1, sizeof *bs->fric_z);
    bs->fric_n = calloc(nbody ? nbody : 1, sizeof *bs->fric_n);
    if (!bs->v || !bs->of || !bs->xr || !bs->zr || !bs->fric_x || !bs->fric_z || !bs->fric_n) {
        bodies_free(run);
        return sph_fail(err, SPH_EFAIL, "out of memory for %zu floating bodies", f->n);
    }
    bs->n = f->n;
    for (int i = 0; i < nb; i++)
        bs->of[i] = -1;
    int first = f->nbfm + 1;
    for (size_t b = 0; b < f->n; b++) {
        const struct sph_body_block *q = &f->bodies[b];
        struct sph_body *bd = &bs->v[b];
        enum sph_status st = SPH_OK;
        if (q->number != (int)b + 1)
            st = sph_fail(err, SPH_EINPUT,
                          "%s: body %zu: i_num_FB: expected the bodies numbered 1, 2, ... in "
                          "order, got '%d'",
                          path, b + 1, q->number);
        else if (q->last < first || q->last > nb)
            st = sph_fail(err, SPH_EINPUT,
                          "%s: body %zu: nb_FB: expected its last particle between %d and nb = "
                          "%d, got '%d'",
                          path, b + 1, first, nb, q->last);
        else if (!(q->mass > 0))
            st = sph_fail(err, SPH_EFAIL,
                          "floating body %zu (%s), t = %.9g s: bigMass: expected a mass > 0, "
                          "got '%.9g'",
                          b + 1, path, (double)run->time, (double)q->mass);
        else if (!(q->inertia > 0))
            st = sph_fail(err, SPH_EFAIL,
                          "floating body %zu (%s), t = %.9g s: bigInertiaYY: expected a moment "
                          "of inertia > 0, got '%.9g'",
                          b + 1, path, (double)run->time, (double)q->inertia);
        if (st) {
            bodies_free(run);
            return st;
        }
        bd->first = first;
        bd->last = q->last;
        bd->mass = q->mass;
        bd->inertia = q->inertia;
        bd->xdim = q->xdim;
        bd->zdim = q->zdim;
        bd->density = q->density;
        bd->specific_weight = q->specific_weight;
        bd->friction = q->friction;
        /* the centre in position precision, read as the legacy reads it */
        bd->xc = (sph_pos)q->xc_d;
        bd->zc = (sph_pos)q->zc_d;
        bd->u = q->u;
        bd->w = q->w;
        bd->om = q->omega;
        for (int c = first - 1; c < q->last; c++) {
            const size_t s = (size_t)p->slot[c];
            bs->of[c] = (int)b;
            bs->xr[c - f->nbfm] = p->x[s] - bd->xc;
            bs->zr[c - f->nbfm] = p->z[s] - bd->zc;
        }
        first = q->last + 1;
    }
    if (first != nb + 1) {
        bodies_free(run);
        return sph_fail(err, SPH_EINPUT,
                        "%s: the bodies' particles end at %d; expected them to end at nb = %d",
                        path, first - 1, nb);
    }
    bs->u_parallel_max = k->cs0 * R(1.0e-4);
    bs->one_over_u_parallel_max = R(1.0) / bs->u_parallel_max;
    return SPH_OK;
}

/* x_k - x_c of a particle, across the seam where x is periodic: the
 * nearer image (formed in double and rounded to working precision, as
 * the legacy does) */
static sph_pos body_offset_x(const struct sph_run *run, sph_pos x, sph_pos xc)
{
    sph_pos d = x - xc;
    if (!SPH_OPT(run, periodic_x))
        return d;
    const double xmin = (double)run->xmin_container, xmax = (double)run->xmax_container;
    const sph_real half = R(0.5) * run->par.vlx;
    if (d > half)
        d = -(sph_pos)(sph_real)((xmax - (double)x) + ((double)xc - xmin));
    if (-d > half)
        d = (sph_pos)(sph_real)(((double)x - xmin) + (xmax - (double)xc));
    return d;
}

static enum sph_status body_move(struct sph_run *run, size_t b, sph_real dt2, struct sph_err *err)
{
    struct sph_bodies *bs = &run->bodies;
    struct sph_body *bd = &bs->v[b];
    struct sph_particles *p = &run->p;
    const struct sph_params *k = &run->par;
    bd->u_old = bd->u;
    bd->w_old = bd->w;
    bd->xc_old = bd->xc;
    bd->zc_old = bd->zc;
    bd->om_old = bd->om;
    /* the sweep's forces on the particles, summed in case order */
    sph_real fx = R(0.0), fz = R(0.0), t = R(0.0);
    for (int c = bd->first - 1; c < bd->last; c++) {
        const size_t s = (size_t)p->slot[c];
        const int e = c - bs->nbfm;
        fx = fx + p->ax[s];
        fz = fz + p->az[s];
        t = (sph_real)(t + (bs->zr[e] * p->ax[s] - bs->xr[e] * p->az[s]));
    }
    fx = fx + bd->mass * k->grx;
    fz = fz + bd->mass * k->grz;
    /* the non-friction force per particle in friction, for the next
     * sweep's static friction; without contact the legacy counts gravity
     * twice here (it only bounds the friction) */
    if (bd->n_fric > 0) {
        bd->x_nonfric = (fx - bd->x_fric) / (sph_real)bd->n_fric;
        bd->z_nonfric = (fz - bd->z_fric) / (sph_real)bd->n_fric;
    } else {
        bd->x_nonfric = fx + bd->mass * k->grx - bd->x_fric;
        bd->z_nonfric = fz + bd->mass * k->grz - bd->z_fric;
    }
    bd->udot = fx / bd->mass;
    bd->wdot = fz / bd->mass;
    bd->omdot = t / bd->inertia;
    bd->xc = bd->xc_old + dt2 * bd->u;
    bd->zc = bd->zc_old + dt2 * bd->w;
    bd->u = bd->u_old + dt2 * bd->udot;
    bd->w = bd->w_old + dt2 * bd->wdot;
    bd->om = bd->om_old + dt2 * bd->omdot;
    bd->angle = bd->angle + dt2 * bd->om_old; /* as the centre: by the old rate */
    if (SPH_OPT(run, periodic_x)) {
        const double xmin = (double)run->xmin_container, xmax = (double)run->xmax_container;
        if (bd->xc > run->xmax_container)
            bd->xc = (sph_pos)(sph_real)(((double)bd->xc - xmax) + xmin);
        else if (bd->xc < run->xmin_container)
            bd->xc = (sph_pos)(sph_real)(xmax - (xmin - (double)bd->xc));
    }
    /* each particle by its old velocity, then the body's motion at it */
    for (int c = bd->first - 1; c < bd->last; c++) {
        const size_t s = (size_t)p->slot[c];
        const int e = c - bs->nbfm;
        p->x[s] = p->x[s] + dt2 * p->u[s];
        p->z[s] = p->z[s] + dt2 * p->w[s];
        bs->xr[e] = body_offset_x(run, p->x[s], bd->xc);
        bs->zr[e] = p->z[s] - bd->zc;
        p->u[s] = (sph_real)(bd->u + bd->om * bs->zr[e]);
        p->w[s] = (sph_real)(bd->w - bd->om * bs->xr[e]);
    }
    const int out_x = !SPH_OPT(run, periodic_x) &&
                      !(bd->xc >= run->xmin_container && bd->xc <= run->xmax_container);
    if (out_x || !(bd->zc >= run->zmin_container))
        return sph_fail(err, SPH_EFAIL,
                        "step %ld, t = %.9g s: floating body %zu left the domain: its centre is "
                        "at (%.9g, %.9g) m, outside x in [%.9g, %.9g], z >= %.9g",
                        run->itime + 1, (double)run->time, b + 1, (double)bd->xc, (double)bd->zc,
                        (double)run->xmin_container, (double)run->xmax_container,
                        (double)run->zmin_container);
    return SPH_OK;
}

enum sph_status bodies_move(struct sph_run *run, sph_real dt2, struct sph_err *err)
{
    struct sph_bodies *bs = &run->bodies;
    if (bs->n == 0)
        return SPH_OK;
    for (size_t b = 0; b < bs->n; b++) {
        enum sph_status st = body_move(run, b, dt2, err);
        if (st)
            return st;
    }
    if (SPH_OPT(run, boundary) == BOUNDARY_REPULSIVE)
        normals_update(run, (size_t)bs->nbfm, (size_t)run->par.nb);
    return SPH_OK;
}

enum sph_status bodies_file(const struct sph_run *run, struct sph_bodies_file *f,
                            struct sph_err *err)
{
    const struct sph_bodies *bs = &run->bodies;
    memset(f, 0, sizeof *f);
    f->flag = bs->flag;
    f->nbfm = bs->nbfm;
    if (bs->n == 0)
        return SPH_OK;
    f->bodies = calloc(bs->n, sizeof *f->bodies);
    if (!f->bodies)
        return sph_fail(err, SPH_EFAIL, "out of memory");
    f->n = bs->n;
    for (size_t b = 0; b < bs->n; b++) {
        const struct sph_body *bd = &bs->v[b];
        struct sph_body_block *q = &f->bodies[b];
        q->number = (int)b + 1;
        q->mass = (float)bd->mass;
        q->inertia = (float)bd->inertia;
        q->xdim = (float)bd->xdim;
        q->zdim = (float)bd->zdim;
        q->density = (float)bd->density;
        q->specific_weight = (float)bd->specific_weight;
        q->friction = (float)bd->friction;
        q->xc = (float)bd->xc;
        q->zc = (float)bd->zc;
        q->xc_d = (double)bd->xc;
        q->zc_d = (double)bd->zc;
        q->centre_double = sizeof(sph_pos) == sizeof(double);
        q->u = (float)bd->u;
        q->w = (float)bd->w;
        q->omega = (float)bd->om;
        q->last = bd->last;
    }
    return SPH_OK;
}
