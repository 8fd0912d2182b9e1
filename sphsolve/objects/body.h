/* Floating bodies (SOLVER_SPEC.md §9.4): rigid bodies of boundary
 * particles moved by the forces the force sweep puts on their particles
 * (forces, not accelerations: riemann_sweep.c with repulsive boundaries,
 * interaction.c with dynamic ones), gravity and contact.
 * Unlike the prescribed objects (objects.h), a body moves at every stage
 * of a step, by half the step each time (two explicit half steps per
 * predictor-corrector or symplectic step, as the legacy), from the forces
 * of that stage's sweep:
 *   F = sum f_k + M g, T = sum (z_k - z_c) f_x,k - (x_k - x_c) f_z,k,
 *   r_c += dt/2 U_old, U += dt/2 F/M, Omega += dt/2 T/I,
 *   each particle moved by its old velocity, then given U + Omega x r. */
#ifndef SPH_BODY_H
#define SPH_BODY_H

#include "../run.h"
#include "io_objects.h"

/* The bodies of Floating_Bodies.txt (or .RESTART) f, read from path:
 * checks their particle ranges against the case, their mass and inertia
 * (SPH_EFAIL, naming the body and the value: a run cannot start with
 * them), and sets up each particle's offset from its centre. */
enum sph_status bodies_init(struct sph_run *run, const struct sph_bodies_file *f,
                            const char *path, struct sph_err *err);
void bodies_free(struct sph_run *run);

/* Moves every body by dt2 from the forces of the last sweep, then the
 * walls of their particles (repulsive boundaries); SPH_EFAIL when a body's
 * centre leaves the domain. */
enum sph_status bodies_move(struct sph_run *run, sph_real dt2, struct sph_err *err);

/* A stage's half step of the bodies: bodies_move, except in a run's first
 * step (the legacy's bodies start moving in the second) */
static inline enum sph_status bodies_stage(struct sph_run *run, sph_real dt2, struct sph_err *err)
{
    return run->itime > 0 ? bodies_move(run, dt2, err) : SPH_OK;
}

/* Floating_Bodies.RESTART's contents: the bodies' current state (b
 * borrows run's arrays: free only b->bodies) */
enum sph_status bodies_file(const struct sph_run *run, struct sph_bodies_file *b,
                            struct sph_err *err);

#endif
