/* Exact resume: after every PART output the run's whole state goes to
 * DIR/RESUME.bin (formats/io_resume.h), and `sphsolve --resume DIR`
 * continues from it so that the finished run's files are byte-identical
 * to an uninterrupted run's. Unlike the legacy RESTART (8 digits of the
 * time and dt, positions as printed), it keeps every value at full
 * precision, the storage order, the clocks and counters, the grid, the
 * output options and the lengths DT and ENERGY had. */
#ifndef SPH_RESUME_H
#define SPH_RESUME_H

#include "run.h"

#define RESUME_FILE "RESUME.bin"

/* The state between two steps, after a PART output. */
enum sph_status resume_write(struct sph_run *run, struct sph_err *err);
/* Reads RESUME.bin into run (INDAT already read; its text must be the
 * one the run started with): particles, clocks, grid and output options.
 * *found = 0 when the directory has no snapshot (the run had written no
 * PART file yet: it starts from the beginning). */
enum sph_status resume_read(struct sph_run *run, int *found, struct sph_err *err);
/* The moving objects' state and the repulsive walls' geometry from
 * RESUME.bin, once the objects and walls are loaded from the case's files
 * (resume_read came first). */
enum sph_status resume_read_objects(struct sph_run *run, struct sph_err *err);
/* A new run: an older run's snapshot no longer describes the directory. */
enum sph_status resume_discard(struct sph_run *run, struct sph_err *err);

#endif
