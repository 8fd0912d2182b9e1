/* sph_options.h carries what the legacy SPHYSICS.mak selected: for every
 * demo and synthetic case the legacy generator accepted, the options in the
 * generated header are compared with the objects listed in its makefile
 * (GENERATOR_SPEC.md §6.14) and with precision_kind.2D. */
#include <dirent.h>

#include "case_legacy.h"
#include "check.h"
#include "fileio.h"
#include "options_header.h"

struct def {
    char name[64];
    char value[64];
};

static struct def defs[256];
static int ndefs;

static void parse_header(const char *text)
{
    ndefs = 0;
    for (const char *p = text; p && *p;) {
        if (strncmp(p, "#define ", 8) == 0 && ndefs < 256) {
            struct def *d = &defs[ndefs];
            if (sscanf(p + 8, "%63s %63s", d->name, d->value) == 2)
                ndefs++;
        }
        p = strchr(p, '\n');
        if (p)
            p++;
    }
}

/* value of a macro with named values resolved; -999 if missing */
static int value_of(const char *name)
{
    for (int depth = 0; depth < 4; depth++) {
        int i;
        for (i = 0; i < ndefs; i++)
            if (strcmp(defs[i].name, name) == 0)
                break;
        if (i == ndefs)
            return -999;
        char *end;
        long v = strtol(defs[i].value, &end, 10);
        if (*end == '\0')
            return (int)v;
        name = defs[i].value;
    }
    return -999;
}

/* 1 if the macro's value is one of its named values */
static int is_named(const char *name)
{
    for (int i = 0; i < ndefs; i++)
        if (strcmp(defs[i].name, name) == 0)
            return strncmp(defs[i].value, "SPH_", 4) == 0;
    return 0;
}

static int has(const char *mak, const char *object)
{
    char key[128];
    snprintf(key, sizeof key, "%s.o", object); /* also matches .obj */
    return strstr(mak, key) != NULL;
}

static void check_case(const char *input, const char *expected_dir)
{
    char path[4096], *text, *mak;
    size_t len;
    struct sph_err err;
    snprintf(path, sizeof path, "%s/SPHYSICS.mak", expected_dir);
    if (sph_read_file(path, &mak, &len, &err))
        return; /* the legacy refused this case */
    /* the legacy stopped after writing its makefile (t17c): nothing to compare */
    char *out;
    snprintf(path, sizeof path, "%s/../legacy_stdout.txt", expected_dir);
    if (sph_read_file(path, &out, &len, &err) == SPH_OK) {
        int refused = strstr(out, "Generated np =") == NULL;
        free(out);
        if (refused) {
            free(mak);
            return;
        }
    }
    struct sph_case c;
    if (sph_read_file(input, &text, &len, &err) ||
        case_read_legacy(text, len, input, &c, NULL, NULL, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        check_failures++;
        free(mak);
        return;
    }
    free(text);
    struct strbuf sb;
    sb_init(&sb);
    options_header_write(&sb, &c);
    parse_header(sb.data);
    int fails = check_failures;

    /* kernel */
    int kernel = has(mak, "kernel_gaussian_2D")     ? 1
                 : has(mak, "kernel_quadratic_2D")  ? 2
                 : has(mak, "kernel_cubic_2D")      ? 3
                 : has(mak, "kernel_wendland5_2D")  ? 5
                                                    : -1;
    if (kernel > 0)
        CHECK_INT(value_of("SPH_KERNEL"), kernel);
    else
        CHECK(!is_named("SPH_KERNEL"));
    /* time stepping and formulation */
    int cons = has(mak, "_Conservative_2D");
    CHECK_INT(value_of("SPH_CONSERVATIVE"), cons);
    int step = strstr(mak, "step_predictor_corrector") ? 1
               : strstr(mak, "step_verlet")            ? 2
               : strstr(mak, "step_symplectic")        ? 3
                                                       : 4;
    if (is_named("SPH_INTEGRATOR"))
        CHECK_INT(value_of("SPH_INTEGRATOR"), step);
    else
        CHECK_INT(step, 4); /* the legacy treats unknown values as Beeman */
    /* density filter */
    int filter = has(mak, "densityFilter_Shepard_2D") ? 1 : has(mak, "densityFilter_MLS_2D") ? 2 : 0;
    CHECK_INT(value_of("SPH_DENSITY_FILTER") < 0 ? 0 : value_of("SPH_DENSITY_FILTER"), filter);
    /* kernel correction; the ifort makefile swaps KC and KGC */
    int ifort = strstr(mak, "FC=ifort") != NULL;
    int kc = has(mak, "ac_NONE_2D") ? 0 : has(mak, "ac_KC_2D") ? 1 : has(mak, "ac_KGC_2D") ? 2 : -1;
    if (ifort && kc > 0)
        kc = 3 - kc;
    if (kc >= 0)
        CHECK_INT(value_of("SPH_KERNEL_CORRECTION"), kc);
    else
        CHECK(!is_named("SPH_KERNEL_CORRECTION"));
    /* viscosity: the legacy selects laminar + SPS for anything but 1 and 2 */
    int visc = has(mak, "viscosity_artificial_2D") ? 1 : has(mak, "viscosity_laminar_2D") ? 2 : 3;
    if (visc < 3 || is_named("SPH_VISCOSITY"))
        CHECK_INT(value_of("SPH_VISCOSITY"), visc);
    /* equation of state */
    int eos = has(mak, "EoS_Tait_2D") ? 1 : has(mak, "EoS_IdealGas_2D") ? 2 : has(mak, "EoS_Morris_2D") ? 3 : -1;
    CHECK_INT(value_of("SPH_EOS"), eos);
    /* boundaries, floating bodies, Riemann solver and limiter */
    int bc = has(mak, "self_BC_Dalrymple") || strstr(mak, "BC_Dalrymple") ? 2 : 1;
    CHECK_INT(value_of("SPH_BOUNDARY"), bc);
    CHECK_INT(value_of("SPH_FLOATING_BODIES"), strstr(mak, "FloatingBodies") != NULL);
    int riemann = has(mak, "approx_RiemannSolver_Conservative_2D")      ? 1
                  : has(mak, "approx_RiemannSolver_NonConservative_2D") ? 2
                                                                         : 0;
    CHECK_INT(value_of("SPH_RIEMANN"), riemann);
    CHECK_INT(value_of("SPH_LIMITER"), has(mak, "limiter_betaMinMod_2D"));
    /* position precision */
    char *prec;
    snprintf(path, sizeof path, "%s/precision_kind.2D", expected_dir);
    if (sph_read_file(path, &prec, &len, &err) == SPH_OK) {
        int kind = strstr(prec, "kind_XZ= 8") ? 2 : 1;
        CHECK_INT(value_of("SPH_PRECISION_XZ"), kind);
        free(prec);
    }
    /* periodicity and objects come from the case */
    CHECK_INT(value_of("SPH_PERIODIC_X"), c.periodic[0] == 1);
    CHECK_INT(value_of("SPH_GATE"), c.gates.n > 0);
    if (check_failures != fails)
        fprintf(stderr, "  in %s\n", input);
    else
        printf("ok %s\n", input);
    case_free(&c);
    sb_free(&sb);
    free(mak);
}

int main(int argc, char **argv)
{
    const char *dir = legacy_dir();
    if (!dir) {
        printf("SKIP: SPH_LEGACY_DIR is not set and ../shared/legacy was not found\n");
        return SKIP_CODE;
    }
    const char *ours = argc > 1 ? argv[1] : "cases";
    char input[8192], expected[8192];
    int n = 0;
    static const int demos[] = {1, 2, 3, 6, 7};
    for (size_t k = 0; k < sizeof demos / sizeof demos[0]; k++) {
        snprintf(input, sizeof input, "%s/cases/Case%d/Case%d.txt", dir, demos[k], demos[k]);
        snprintf(expected, sizeof expected, "%s/gen/Case%d", dir, demos[k]);
        check_case(input, expected);
        snprintf(input, sizeof input, "%s/Case%d/Case%d.txt", ours, demos[k], demos[k]);
        check_case(input, expected);
        n += 2;
    }
    char syn[4096];
    snprintf(syn, sizeof syn, "%s/gen-synthetic", dir);
    DIR *d = opendir(syn);
    CHECK(d != NULL);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        snprintf(input, sizeof input, "%s/%s/input.txt", syn, e->d_name);
        snprintf(expected, sizeof expected, "%s/%s/expected", syn, e->d_name);
        check_case(input, expected);
        n++;
    }
    if (d)
        closedir(d);
    /* the header compiles under -Wundef: checked by header_compile.sh */
    printf("%d case files checked\n", n);
    return check_summary("test_options_header");
}
