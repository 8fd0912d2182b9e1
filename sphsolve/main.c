/* sphsolve: runs a case directory written by sphgen (or by the legacy
 * SPHYSICSgen_2D) and writes the legacy output files into it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "load.h"
#include "output.h"
#include "parallel.h"
#include "simulation.h"
#include "sph_version.h"

static void usage(FILE *fp)
{
    fputs("usage: sphsolve [options] [DIR]\n"
          "\n"
          "Runs the case in DIR (default: the current directory): reads INDAT, IPART\n"
          "(or, on a restart, RESTART and PART_nnnn) and the moving-object files, and\n"
          "writes PART_nnnn, DT, ENERGY, RESTART, EPART (and DETPART_nnnn) there.\n"
          "\n"
          "options:\n"
          "  -q, --quiet    no progress lines\n"
          "  -t, --threads N  number of threads (default: OMP_NUM_THREADS, else all\n"
          "                 cores); results do not depend on it\n"
          "      --check    read and check the case, then stop (exit 0 if it would run)\n"
          "      --trace    write a PART file after every step (the legacy trick of\n"
          "                 INDAT out = 1e-5, trec_ini = -1e-5, without editing INDAT)\n"
          "  -h, --help     this text\n"
          "      --version  version and build\n"
          "\n"
          "exit status: 0 success, 1 run failure, 2 bad input or usage\n",
          fp);
}

int main(int argc, char **argv)
{
    const char *dir = ".";
    int quiet = 0, trace = 0, check = 0, ndirs = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("sphsolve (sphysics-c) %s (%s), %s arithmetic, %s\n", SPH_VERSION_STRING,
                   SPH_GIT_REVISION, SPH_REAL_NAME,
                   SPH_SPECIALISED ? "specialised at compile time (sph_options.h)"
                                   : "options read from INDAT");
            return 0;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (!strcmp(a, "--trace")) {
            trace = 1;
        } else if (!strcmp(a, "--check")) {
            check = 1;
        } else if (!strcmp(a, "-t") || !strcmp(a, "--threads")) {
            char *end = NULL;
            long t = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : 0;
            if (i + 1 == argc || *end || t < 1 || t > 4096) {
                fprintf(stderr, "sphsolve: %s: expected a thread count >= 1, got '%s'\n", a,
                        i + 1 < argc ? argv[i + 1] : "nothing");
                return 2;
            }
            sph_set_threads((int)t);
            i++;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "sphsolve: unknown option '%s' (try --help)\n", a);
            return 2;
        } else {
            dir = a;
            if (++ndirs > 1) {
                fprintf(stderr, "sphsolve: more than one case directory given\n");
                return 2;
            }
        }
    }
    static struct sph_run run;
    run.log = stdout;
    run.quiet = quiet;
    run.trace = trace;
    struct sph_err err = {{0}};
    enum sph_status st = load_case(&run, dir, &err);
    if (st) {
        fprintf(stderr, "sphsolve: %s\n", err.msg);
        run_free(&run);
        return st;
    }
    if (!quiet)
        printf("sphsolve %s: %s: np = %d (boundary %d, fixed %d), kernel %d, h = %.9g, "
               "dt = %.9g, tmax = %.9g, out = %.9g, %s arithmetic, %d thread(s)\n",
               SPH_VERSION_STRING, dir, run.par.np, run.par.nb, run.par.nbf, run.opt.kernel,
               (double)run.par.h, (double)run.dt, (double)run.par.tmax, (double)run.par.out,
               SPH_REAL_NAME, sph_threads());
    if (check) {
        if (!quiet)
            printf("%s: the case reads and its options are implemented\n", dir);
        run_free(&run);
        return 0;
    }
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    st = simulation_run(&run, &err);
    clock_gettime(CLOCK_MONOTONIC, &b);
    double wall = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
    if (st) {
        fprintf(stderr, "sphsolve: %s\n", err.msg);
    } else if (!quiet) {
        printf("done: %ld steps to t = %.9g s in %.1f s (%.3g particle-steps/s); %ld particle(s) "
               "left the domain; %d PART files, %zu files written in %s\n",
               run.itime, (double)run.time, wall,
               wall > 0 ? (double)run.itime * run.par.np / wall : 0.0, run.removed, run.ngrab,
               run.nwritten, dir);
    }
    output_close(&run);
    run_free(&run);
    return st;
}
