/* What a run tells its user on stdout: the resolved options at the start,
 * progress while it runs, a summary at the end. On a terminal progress is
 * a bar redrawn in place (simulated time / tmax, steps/s, ETA); otherwise
 * one line per output, so logs stay readable. --quiet prints nothing,
 * --verbose adds every INDAT value and the list of files written.
 *
 * The run's log, sph.out in the case directory (where the legacy keeps
 * its log), gets the same whatever the options: the options with every
 * INDAT value, a line per output, every event (a particle leaving the
 * domain), the error that stopped the run and the summary. A resumed run
 * adds to it. */
#ifndef SPH_REPORT_H
#define SPH_REPORT_H

#include "run.h"

#define REPORT_LOG_FILE "sph.out"

void report_start(struct sph_run *run, const char *dir);
/* Opens sph.out (after report_start; not for --check) and writes the head. */
enum sph_status report_log_open(struct sph_run *run, const char *dir, struct sph_err *err);
/* A message for the user and the log (a line, with its newline). */
void report_event(struct sph_run *run, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* After every step: redraws the bar now and then (cheap otherwise). */
void report_step(struct sph_run *run);
/* After a particle file (`what`: its name). */
void report_output(struct sph_run *run, const char *what);
/* The summary; why: the error that stopped the run, or NULL. Closes the log. */
void report_summary(struct sph_run *run, const char *dir, int failed, const char *why);

#endif
