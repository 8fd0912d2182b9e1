/* sphgen: reads a legacy Case file and writes the initial particles (IPART),
 * the run data (INDAT), matlabin, the feature files and sph_options.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_legacy.h"
#include "case_print.h"
#include "fileio.h"
#include "gen.h"
#include "gen_output.h"
#include "sph_version.h"

static void usage(FILE *fp)
{
    fputs("usage: sphgen [options] [CASEFILE]\n"
          "       sphgen < CaseN.txt > CaseN.out\n"
          "\n"
          "Reads a legacy SPHysics Case file (standard input when CASEFILE is absent\n"
          "or '-') and writes IPART, INDAT, matlabin, obstacle, wavemaker, gate,\n"
          "Tsunami_Landslide.txt, Floating_Bodies.txt, NORMALS.init (repulsive\n"
          "boundaries), RESTART (new run with checkpoints) and sph_options.h.\n"
          "Nothing is written unless the whole case is valid.\n"
          "\n"
          "options:\n"
          "  -o, --output DIR  write the files into DIR (default: the current directory)\n"
          "      --dump        print the case as read, write nothing\n"
          "  -q, --quiet       print only warnings and errors\n"
          "  -h, --help        this text\n"
          "      --version     version\n"
          "\n"
          "exit status: 0 success, 1 failure (I/O), 2 bad input or usage\n",
          fp);
}

int main(int argc, char **argv)
{
    const char *input = NULL, *outdir = ".";
    int dump = 0, quiet = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("sphgen (sphysics-c) %s\n", SPH_VERSION_STRING);
            return 0;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (++i == argc) {
                fprintf(stderr, "sphgen: %s needs a directory\n", a);
                return 2;
            }
            outdir = argv[i];
        } else if (!strcmp(a, "--dump")) {
            dump = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "sphgen: unknown option '%s' (try --help)\n", a);
            return 2;
        } else if (input) {
            fprintf(stderr, "sphgen: more than one case file given ('%s', '%s')\n", input, a);
            return 2;
        } else {
            input = a;
        }
    }

    struct sph_err err = {{0}};
    char *text = NULL;
    size_t len = 0;
    const char *name = input && strcmp(input, "-") ? input : "<stdin>";
    enum sph_status st = input && strcmp(input, "-") ? sph_read_file(input, &text, &len, &err)
                                                     : sph_read_stream(stdin, name, &text, &len, &err);
    if (st) {
        fprintf(stderr, "sphgen: %s\n", err.msg);
        return st;
    }

    struct sph_case c;
    st = case_read_legacy(text, len, name, &c, quiet ? NULL : dump ? stderr : stdout, stderr, &err);
    free(text);
    if (st) {
        fprintf(stderr, "sphgen: %s\n", err.msg);
        case_free(&c);
        return st;
    }
    if (dump) {
        case_print(stdout, &c);
        case_free(&c);
        return 0;
    }

    struct gen g;
    struct outset set;
    st = gen_run(&g, &c, &err);
    if (!st)
        st = outset_init(&set, outdir, &err);
    if (!st) {
        st = gen_outputs(&g, &set, &err);
        if (!st)
            st = outset_commit(&set, &err);
        if (!st && !quiet) {
            printf("sphgen %s: %s\n", SPH_VERSION_STRING, c.source);
            printf("  particles np = %zu: boundary nb = %d (fixed nbf = %d, moving to %d), "
                   "fluid %zu\n",
                   g.p.n, g.nb, g.nbf, g.nbfm, g.p.n - (size_t)g.nb);
            printf("  h = %.9g, B = %.9g, rho0 = %.9g\n", (double)g.h, (double)g.B,
                   (double)g.rho0);
            printf("  wrote into %s:", outdir);
            for (size_t i = 0; i < set.n; i++)
                printf(" %s", set.files[i].name);
            printf("\n");
        }
        outset_free(&set);
    }
    if (st)
        fprintf(stderr, "sphgen: %s\n", err.msg);
    gen_free(&g);
    case_free(&c);
    return st;
}
