/* Variable time step (Monaghan 1989; SOLVER_SPEC.md §3.1):
 *   dt1 = sqrt(h / |a|) for the particle with the largest SPH acceleration
 *   (chosen without gravity, evaluated with it),
 *   dt2 = h / (c_max + h max_ij v.r/(r^2 + eta^2)),
 *   dt_new = CFL min(dt1, dt2). */
#ifndef SPH_TIMESTEP_H
#define SPH_TIMESTEP_H

#include "run.h"

/* Sets run->dtinfo and returns dt_new. */
sph_real timestep_variable(struct sph_run *run);

/* The same in parts, for a pass that has the particles at hand anyway:
 * inside a parallel region each thread scans its parts of the particles
 * from timestep_first on (timestep_scan, before the pass changes their
 * sound speeds) and merges what it found (timestep_merge, under a
 * critical section); after the region timestep_finish sets run->dtinfo
 * and returns dt_new, as timestep_variable would have. */
struct timestep_max {
    sph_real fa, cs; /* the largest |a| (of particle i, -1: none) and sound speed */
    long i;
};
#define TIMESTEP_MAX_NONE ((struct timestep_max){-1000, -1000, -1})
size_t timestep_first(const struct sph_run *run);
void timestep_scan(const struct sph_run *run, size_t a, size_t b, struct timestep_max *m);
void timestep_merge(struct timestep_max *into, const struct timestep_max *m);
sph_real timestep_finish(struct sph_run *run, const struct timestep_max *m);

/* The conservative formulation's (SOLVER_SPEC.md §3.1; its rates are
 * forces, ax = d(V rho u)/dt with gravity): the largest |a| chosen without
 * gravity, (sum of its components' squares)^(1/4)/sqrt(V rho) in dt1, and
 * with floating bodies their particles' forces and speeds taken too. Sets
 * run->dtinfo and returns dt_new. */
sph_real timestep_conservative(struct sph_run *run);

#endif
