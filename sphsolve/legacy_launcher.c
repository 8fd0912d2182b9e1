/* sphsolve-legacy: the legacy-exact solver for every case. The legacy
 * compiled its positions in float or in double (the Case file's XYZ
 * precision, precision_kind.2D); so are our two legacy-exact engines,
 * sphsolve-legacy-xz1 and sphsolve-legacy-xz2. This front end picks the
 * one the case needs and runs it with the same arguments:
 *   - from SPH_PRECISION_XZ in the case's sph_options.h (written by our
 *     sphgen);
 *   - else from --positions single|double (a case the legacy generator
 *     wrote has no sph_options.h; the legacy's precision_kind.2D is not
 *     among its outputs);
 *   - else single, as the demo dam breaks ask.
 * --positions also overrides the header, with a note. The engines sit
 * beside this program in the build tree and in libexec/sphysics-c when
 * installed. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sph_axes.h"

#ifndef SPH_LIBEXEC_DIR
#define SPH_LIBEXEC_DIR "../libexec/sphysics-c"
#endif

/* SPH_PRECISION_XZ of DIR/sph_options.h: 1, 2, 0 if there is no header,
 * -1 if it has no readable value */
static int header_precision(const char *dir, char *path, size_t size)
{
    snprintf(path, size, "%s/sph_options.h", dir);
    FILE *fp = fopen(path, "r");
    if (!fp)
        return 0;
    char line[512], name[128];
    int value = -1;
    while (fgets(line, sizeof line, fp)) {
        static const char key[] = "#define SPH_PRECISION_XZ ";
        if (strncmp(line, key, sizeof key - 1) != 0 ||
            sscanf(line + sizeof key - 1, "%127s", name) != 1)
            continue;
#define SPH_PRECISION_NAME(a, NAME, lower, v, text, solver)                                       \
    if (!strcmp(name, "SPH_PRECISION_XZ_" #NAME))                                                 \
        value = v;
        SPH_PRECISION_XZ_LIST(SPH_PRECISION_NAME, _)
#undef SPH_PRECISION_NAME
        if (value < 0)
            value = atoi(name) == 1 || atoi(name) == 2 ? atoi(name) : -1;
        break;
    }
    fclose(fp);
    return value;
}

static int is_option_with_value(const char *a)
{
    return !strcmp(a, "--output") || !strcmp(a, "-t") || !strcmp(a, "--threads");
}

int main(int argc, char **argv)
{
    const char *dir = ".";
    int forced = 0; /* from --positions */
    char **args = calloc((size_t)argc + 1, sizeof *args);
    if (!args) {
        fputs("sphsolve-legacy: out of memory\n", stderr);
        return 1;
    }
    int n = 0, help = 0;
    args[n++] = argv[0];
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = NULL;
        if (!strcmp(a, "--positions")) {
            if (i + 1 >= argc) {
                fputs("sphsolve-legacy: --positions: expected single or double\n", stderr);
                free(args);
                return 2;
            }
            v = argv[++i];
        } else if (!strncmp(a, "--positions=", 12)) {
            v = a + 12;
        }
        if (v) {
            if (!strcmp(v, "single"))
                forced = 1;
            else if (!strcmp(v, "double"))
                forced = 2;
            else {
                fprintf(stderr,
                        "sphsolve-legacy: --positions: expected single or double, got '%s'\n", v);
                free(args);
                return 2;
            }
            continue;
        }
        if (!strcmp(a, "-h") || !strcmp(a, "--help"))
            help = 1;
        args[n++] = argv[i];
        if (is_option_with_value(a) && i + 1 < argc)
            args[n++] = argv[++i];
        else if (a[0] != '-')
            dir = a;
    }
    args[n] = NULL;

    char header[PATH_MAX + 32];
    int xz = header_precision(dir, header, sizeof header);
    if (xz < 0) {
        fprintf(stderr,
                "sphsolve-legacy: %s: SPH_PRECISION_XZ: expected SPH_PRECISION_XZ_SINGLE or "
                "SPH_PRECISION_XZ_DOUBLE\n",
                header);
        free(args);
        return 2;
    }
    if (forced && xz && forced != xz)
        fprintf(stderr, "sphsolve-legacy: note: --positions %s overrides %s (%s)\n",
                forced == 2 ? "double" : "single", header, xz == 2 ? "double" : "single");
    if (forced)
        xz = forced;
    if (!xz)
        xz = 1;

    /* the engine: beside this program, else in the libexec directory */
    char self[PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len <= 0) {
        fprintf(stderr, "sphsolve-legacy: cannot find its own location: %s\n", strerror(errno));
        free(args);
        return 1;
    }
    self[len] = '\0';
    char *slash = strrchr(self, '/');
    if (slash)
        slash[1] = '\0';
    char engine[PATH_MAX + 64];
    snprintf(engine, sizeof engine, "%ssphsolve-legacy-xz%d", self, xz);
    if (access(engine, X_OK) != 0)
        snprintf(engine, sizeof engine, "%s%s/sphsolve-legacy-xz%d", self, SPH_LIBEXEC_DIR, xz);
    if (help)
        printf("sphsolve-legacy: the legacy-exact solver; positions in float or double from the\n"
               "case's sph_options.h (SPH_PRECISION_XZ), or from\n"
               "      --positions single|double   (a case the legacy generator wrote)\n"
               "the engine for this case: %s\n\n",
               engine);
    fflush(stdout);
    args[0] = engine;
    execv(engine, args);
    fprintf(stderr, "sphsolve-legacy: cannot run %s: %s\n", engine, strerror(errno));
    free(args);
    return 1;
}
