/* Reading a case directory: INDAT (checked against what this solver
 * implements), the particle file (IPART, or PART_nnnn on a restart) and the
 * moving-object files; then the derived constants and the cell grid. */
#ifndef SPH_LOAD_H
#define SPH_LOAD_H

#include "run.h"

enum sph_status load_case(struct sph_run *run, const char *dir, struct sph_err *err);
void run_free(struct sph_run *run);
/* derived constants of run->par (SOLVER_SPEC.md §1.3) */
void params_derive(struct sph_run *run);

#endif
