/* Every demo Case file parses into the case model: the legacy originals in
 * ../shared/legacy/cases and our own in cases/ (argv[1]), which must give
 * the same model. Key fields are checked against the demo texts. */
#include "case_legacy.h"
#include "case_print.h"
#include "check.h"
#include "fileio.h"

static int parse(const char *path, struct sph_case *c)
{
    char *text;
    size_t len;
    struct sph_err err;
    if (sph_read_file(path, &text, &len, &err) ||
        case_read_legacy(text, len, path, c, NULL, NULL, &err)) {
        fprintf(stderr, "%s\n", err.msg);
        check_failures++;
        return -1;
    }
    free(text);
    return 0;
}

static void check_demo(int n, const struct sph_case *c)
{
    switch (n) {
    case 1:
        CHECK_INT(c->kernel, 5);
        CHECK_INT(c->density_filter, 2);
        CHECK_INT(c->filter_period, 30);
        CHECK_INT(c->boundary, 2);
        CHECK_INT(c->dbc_period, 15);
        CHECK_INT(c->geometry, GEOM_BOX);
        CHECK_INT(c->lattice, 2);
        CHECK(c->lx == 4.0f && c->lz == 4.0f && c->dx == 0.03 && c->dz == 0.03);
        CHECK_INT(c->fills.n, 1);
        CHECK(c->fills.n == 1 && c->fills.v[0].xmax == 1.0 && c->fills.v[0].zmax == 2.0);
        CHECK(c->tmax == 3.0f && c->out == 0.02f && c->h_coefficient == 0.92f);
        CHECK_INT(c->precision, 1);
        break;
    case 2:
        CHECK_INT(c->kernel, 3);
        CHECK_INT(c->density_filter, 0);
        CHECK_INT(c->gates.n, 1);
        CHECK(c->gates.n == 1 && c->gates.v[0].x == 0.388 && c->gates.v[0].vz == 1.5f &&
              c->gates.v[0].zmax == 0.16);
        CHECK_INT(c->fills.n, 2);
        CHECK(c->fills.n == 2 && c->fills.v[1].xmin == 0.40 && c->fills.v[1].zmax == 0.018);
        CHECK(c->tmax == 1.2f && c->out == 0.01f);
        break;
    case 3:
        CHECK_INT(c->geometry, GEOM_BEACH);
        CHECK_INT(c->integrator, 3);
        CHECK_INT(c->viscosity, 3);
        CHECK_INT(c->boundary, 1);
        CHECK(c->wall_viscosity == 1.0e-5f);
        CHECK(c->flat_length == 1.0f && c->slope_deg == 4.2364f);
        CHECK_INT(c->wavemakers.n, 1);
        CHECK(c->wavemakers.n == 1 && c->wavemakers.v[0].type == 2 &&
              c->wavemakers.v[0].flap_length == 0.1344f && c->wavemakers.v[0].nfreq == 1 &&
              c->wavemakers.v[0].freq[0].stroke == 0.2422f);
        CHECK(c->fill_flat == 1 && c->fill_slope == 1 && c->beach_slope.xmin == 1.01);
        CHECK_INT(c->precision, 2);
        break;
    case 4:
        CHECK_INT(c->geometry, GEOM_BEACH);
        CHECK_INT(c->has_wedge, 1);
        CHECK(c->wedge.big_delta == 0.3f && c->wedge.length == 0.91f && c->wedge.dxw == 0.04);
        CHECK_INT(c->wavemakers.n, 0);
        break;
    case 6:
        CHECK_INT(c->bodies.n, 3);
        CHECK(c->bodies.n == 3 && c->bodies.v[2].omega == 10.0f &&
              c->bodies.v[1].x_bottom_left == 2.70f);
        CHECK_INT(c->riemann, 1);
        CHECK(c->tvd == 1 && c->beta_lim == 1.3f);
        CHECK_INT(c->density_filter, 0);
        break;
    case 7:
        CHECK_INT(c->obstacles.n, 1);
        CHECK(c->obstacles.n == 1 && c->obstacles.v[0].shape == OBST_TRAPEZOID &&
              c->obstacles.v[0].tx[3] == 10.62f && c->obstacles.v[0].tz[3] == 0.457f);
        CHECK(c->wavemakers.n == 1 && c->wavemakers.v[0].type == 3);
        CHECK(c->wavemakers.n == 1 && strcmp(c->wavemakers.v[0].file_name, "FocusWavePaddle.dat") == 0);
        CHECK_INT(c->riemann, 1);
        break;
    case 8:
        CHECK_INT(c->periodic[0], 1);
        CHECK_INT(c->obstacles.n, 1);
        CHECK(c->obstacles.n == 1 && c->obstacles.v[0].kind == 2 && c->obstacles.v[0].ndens == 2 &&
              c->obstacles.v[0].slope_deg == 90.0f);
        CHECK_INT(c->bodies.n, 2);
        CHECK(c->bodies.n == 2 && c->bodies.v[1].friction == 0.0f);
        CHECK_INT(c->fills.n, 1);
        break;
    }
}

/* The models of two files agree in everything but their source name and
 * the compiler line. */
static void same_model(const struct sph_case *a, const struct sph_case *b)
{
    char *ta = NULL, *tb = NULL;
    size_t la = 0, lb = 0;
    FILE *fa = open_memstream(&ta, &la), *fb = open_memstream(&tb, &lb);
    struct sph_case ca = *a, cb = *b;
    strcpy(ca.source, "x");
    strcpy(cb.source, "x");
    ca.compiler = cb.compiler = 0;
    case_print(fa, &ca);
    case_print(fb, &cb);
    fclose(fa);
    fclose(fb);
    if (strcmp(ta, tb) != 0) {
        fprintf(stderr, "%s and %s give different models\n", a->source, b->source);
        check_failures++;
    }
    free(ta);
    free(tb);
}

int main(int argc, char **argv)
{
    static const int demos[] = {1, 2, 3, 4, 6, 7, 8};
    const char *ours = argc > 1 ? argv[1] : "cases";
    const char *legacy = legacy_dir();
    for (size_t k = 0; k < sizeof demos / sizeof demos[0]; k++) {
        int n = demos[k];
        char path[4096];
        struct sph_case mine, theirs;
        snprintf(path, sizeof path, "%s/Case%d/Case%d.txt", ours, n, n);
        if (parse(path, &mine))
            continue;
        printf("---- %s\n", path);
        case_print(stdout, &mine);
        check_demo(n, &mine);
        if (legacy) {
            snprintf(path, sizeof path, "%s/cases/Case%d/Case%d.txt", legacy, n, n);
            if (parse(path, &theirs) == 0) {
                check_demo(n, &theirs);
                same_model(&mine, &theirs);
                case_free(&theirs);
            }
        }
        case_free(&mine);
    }
    int failures = check_summary("test_case_parse");
    if (!failures && !legacy) {
        /* half the test did not run: say so as a skip, not a pass */
        printf("SKIP: SPH_LEGACY_DIR is not set and ../shared/legacy was not found: only our "
               "own cases/ were checked (they pass)\n");
        return SKIP_CODE;
    }
    return failures;
}
