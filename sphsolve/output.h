/* The legacy output files, in their formats and cadence
 * (SOLVER_SPEC.md §2.1, §8): PART_nnnn, DETPART_nnnn and EPART (each also
 * appends a DT line and rewrites Floating_Bodies.RESTART), RESTART after
 * each PART, ENERGY records. Particle files are written whole under a
 * temporary name and renamed; DT and ENERGY grow by whole lines. With
 * --output hdf5 the PART snapshots go to PART.h5 (io_h5.h), with or
 * instead of the PART_nnnn files; EPART, DT, ENERGY and RESTART stay. */
#ifndef SPH_OUTPUT_H
#define SPH_OUTPUT_H

#include "run.h"

enum sph_status output_open(struct sph_run *run, int append_dt, struct sph_err *err);
/* A resumed run (resume.h): DT and ENERGY cut back to their lengths at the
 * snapshot, temporaries of the interrupted writers removed. */
enum sph_status output_resume(struct sph_run *run, struct sph_err *err);
enum sph_status output_part(struct sph_run *run, struct sph_err *err);
enum sph_status output_detpart(struct sph_run *run, struct sph_err *err);
enum sph_status output_epart(struct sph_run *run, struct sph_err *err);
enum sph_status output_energy(struct sph_run *run, struct sph_err *err);
/* Writes particle state (as given) to DIR/name. */
enum sph_status output_particles(struct sph_run *run, const char *name, const sph_pos *x,
                                 const sph_pos *z, const sph_real *u, const sph_real *w,
                                 const sph_real *rho, const sph_real *p, struct sph_err *err);
/* PART.h5 (--output hdf5): opened before the first output (a restart
 * adds to it), closed at the end with its XDMF index PART.xmf. */
enum sph_status output_h5_open(struct sph_run *run, struct sph_err *err);
enum sph_status output_h5_snapshot(struct sph_run *run, int number, const sph_pos *x,
                                   const sph_pos *z, const sph_real *u, const sph_real *w,
                                   const sph_real *rho, const sph_real *p, struct sph_err *err);
enum sph_status output_h5_close(struct sph_run *run, struct sph_err *err);
void output_close(struct sph_run *run);

#endif
