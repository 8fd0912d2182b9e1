/* What a run tells its user on stdout: the resolved options at the start,
 * progress while it runs, a summary at the end. On a terminal progress is
 * a bar redrawn in place (simulated time / tmax, steps/s, ETA); otherwise
 * one line per output, so logs stay readable. --quiet prints nothing,
 * --verbose adds every INDAT value and the list of files written. */
#ifndef SPH_REPORT_H
#define SPH_REPORT_H

#include "run.h"

void report_start(struct sph_run *run, const char *dir);
/* After every step: redraws the bar now and then (cheap otherwise). */
void report_step(struct sph_run *run);
/* After a particle file (`what`: its name). */
void report_output(struct sph_run *run, const char *what);
void report_summary(struct sph_run *run, const char *dir, int failed);

#endif
