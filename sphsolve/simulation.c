#include "simulation.h"

#include <math.h>
#include <string.h>

#include "eos/eos.h"
#include "filter/filter.h"
#include "shifting/shifting.h"
#include "cells.h"
#include "integrator/integrator.h"
#include "output.h"
#include "report.h"
#include "resume.h"

static int unsound(const struct sph_particles *p, size_t i)
{
    return !(p->rho[i] > 0) || !isfinite(p->rho[i]) || !isfinite(p->x[i]) ||
           !isfinite(p->z[i]) || !isfinite(p->u[i]) || !isfinite(p->w[i]);
}

/* The first particle whose state is not finite, or whose density is not
 * positive; -1 when all are sound. In the threads' shares of the particle
 * loops, so that each thread reads the particles in its cache. */
static long first_unsound(const struct sph_run *run)
{
    const struct sph_particles *p = &run->p;
    const size_t n = p->n, nb = (size_t)run->par.nb;
    size_t first = n;
#pragma omp parallel reduction(min : first)
    {
        size_t a, b;
        sph_share(&run->shares, 0, nb, &a, &b);
        for (size_t i = a; i < b; i++)
            if (i < first && unsound(p, i))
                first = i;
        sph_share(&run->shares, nb, n, &a, &b);
        for (size_t i = a; i < b; i++)
            if (i < first && unsound(p, i))
                first = i;
    }
    return first < n ? (long)first : -1;
}

/* Writes the state at the start of the failed step (the integrator keeps
 * it) as the next PART file, so the run can be inspected. */
static void save_last_good(struct sph_run *run, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    const size_t first = (size_t)run->par.nstart - 1;
    for (size_t i = first; i < p->n; i++) {
        p->x[i] = p->xo[i];
        p->z[i] = p->zo[i];
        p->u[i] = p->uo[i];
        p->w[i] = p->wo[i];
        p->rho[i] = p->rhoo[i];
        eos_particle(run, i);
    }
    run->ngrab++;
    char name[32];
    snprintf(name, sizeof name, "PART_%04d", run->ngrab);
    struct sph_err e2;
    if (run->h5 && output_h5_snapshot(run, run->ngrab, p->x, p->z, p->u, p->w, p->rho, p->p, &e2))
        return;
    if (!run->out_legacy) {
        size_t n = strlen(err->msg);
        snprintf(err->msg + n, sizeof err->msg - n,
                 "; the state before this step (t = %.9g s) is snapshot %d of PART.h5",
                 (double)run->time, run->ngrab);
    } else if (output_particles(run, name, p->x, p->z, p->u, p->w, p->rho, p->p, &e2) == SPH_OK) {
        size_t n = strlen(err->msg);
        snprintf(err->msg + n, sizeof err->msg - n,
                 "; the state before this step (t = %.9g s) is in %s", (double)run->time, name);
    }
}

enum sph_status simulation_run(struct sph_run *run, struct sph_err *err)
{
    const struct sph_params *k = &run->par;
    enum sph_status st;
    if (run->resumed) {
        /* the files as they were at the snapshot; the clocks came with it */
        st = output_resume(run, err);
        if (!st)
            st = output_h5_open(run, err);
    } else {
        run->tdetail = 0;
        run->ngrabdet = 0;
        run->grab_e = 0;
        st = output_open(run, k->restart == 1 || k->restart == 3, err);
        if (!st)
            st = output_h5_open(run, err);
        if (!st)
            st = resume_discard(run, err);
        if (!st)
            st = output_energy(run, err);
        /* the first snapshot: a run killed before its first output resumes
         * with its own options */
        if (!st)
            st = resume_write(run, err);
    }
    if (st)
        return st;
    while (run->time < k->tmax) {
        run->visc_dt = 0;
        run->ipoute = run->trace ||
                      ((run->time - k->trec_ini) - k->out * (sph_real)run->ngrab) >= k->out;
        if ((st = integrator_step(run, err)))
            return st;
        long bad = first_unsound(run);
        if (bad >= 0 || !(run->dt >= R(1e-12))) {
            if (bad >= 0)
                st = sph_fail(err, SPH_EFAIL,
                              "the run blew up in step %ld at t = %.9g s: particle %ld has "
                              "rho = %.9g, x = %.9g, z = %.9g, u = %.9g, w = %.9g",
                              run->itime + 1, (double)run->time, (long)run->p.id[bad] + 1,
                              (double)run->p.rho[bad], (double)run->p.x[bad],
                              (double)run->p.z[bad], (double)run->p.u[bad], (double)run->p.w[bad]);
            else
                st = sph_fail(err, SPH_EFAIL,
                              "the run blew up in step %ld at t = %.9g s: the time step fell "
                              "to %.3g s",
                              run->itime + 1, (double)run->time, (double)run->dt);
            save_last_good(run, err);
            return st;
        }
        run->itime++;
        run->time = run->time + run->dt;
        if (SPH_OPT(run, shifting) == SHIFTING_LIND)
            shifting_apply(run, run->dt); /* the fluid's positions, after the step */
        report_step(run);
        /* keep the storage in cell order (it does not change the physics),
         * and the threads' parts of it in proportion to their speeds */
        if (run->itime % 10 == 0) {
            sph_shares_balance(&run->shares);
            cells_sort_fluid(run);
        }
        if (run->ipoute) {
            run->ngrab++;
            if ((st = output_part(run, err)))
                return st;
            char name[32];
            snprintf(name, sizeof name, "PART_%04d", run->ngrab);
            report_output(run, name);
        }
        if (SPH_OPT(run, density_filter) > 0 && run->itime % SPH_OPT(run, filter_period) == 0)
            filter_apply(run);
        if (run->grab_e > k->out || run->time == k->trec_ini) {
            if ((st = output_energy(run, err)))
                return st;
            run->grab_e = 0;
        } else {
            run->grab_e = run->grab_e + run->dt;
        }
        run->tdetail = run->tdetail + run->dt;
        if (run->time >= k->t_sta_det && run->time <= k->t_end_det &&
            run->tdetail >= k->dtrec_det) {
            run->tdetail = 0;
            run->ngrabdet++;
            if ((st = output_detpart(run, err)))
                return st;
        }
        /* between two steps, after an output: the state to resume from */
        if (run->ipoute && (st = resume_write(run, err)))
            return st;
    }
    if ((st = resume_write(run, err)) || (st = output_epart(run, err)))
        return st;
    report_output(run, "EPART");
    return SPH_OK;
}
