/* The readers accept every file the legacy programs wrote (generator
 * outputs and solver runs in ../shared/legacy), and writing what they read
 * gives the same bytes back. */
#include <glob.h>

#include "check.h"
#include "fileio.h"
#include "io_dt.h"
#include "io_energy.h"
#include "io_indat.h"
#include "io_matlabin.h"
#include "io_normals.h"
#include "io_objects.h"
#include "io_part.h"
#include "io_restart.h"

enum kind { INDAT, PART, MATLABIN, DT, ENERGY, RESTART, NORMALS, GATE, OBSTACLE, WAVEMAKER, BODIES, WEDGE };

static const struct {
    const char *pattern;
    enum kind kind;
} files[] = {
    {"gen/*/INDAT", INDAT},
    {"gen-synthetic/*/expected/INDAT", INDAT},
    {"runs/*/INDAT", INDAT},
    {"gen/*/IPART", PART},
    {"gen-synthetic/*/expected/IPART", PART},
    {"runs/Case1/PART_000*", PART},
    {"runs/Case1/EPART", PART},
    {"runs/Case2/PART_0010", PART},
    {"runs/Case1-trace/PART_*", PART},
    {"gen/*/matlabin", MATLABIN},
    {"gen-synthetic/*/expected/matlabin", MATLABIN},
    {"runs/*/DT", DT},
    {"runs/*/ENERGY", ENERGY},
    {"runs/*/RESTART", RESTART},
    {"gen/*/NORMALS.init", NORMALS},
    {"gen-synthetic/*/expected/NORMALS.init", NORMALS},
    {"gen/*/gate", GATE},
    {"gen-synthetic/*/expected/gate", GATE},
    {"gen/*/obstacle", OBSTACLE},
    {"gen-synthetic/*/expected/obstacle", OBSTACLE},
    {"gen/*/wavemaker", WAVEMAKER},
    {"gen-synthetic/*/expected/wavemaker", WAVEMAKER},
    {"gen/*/Floating_Bodies.txt", BODIES},
    {"gen-synthetic/*/expected/Floating_Bodies.txt", BODIES},
    {"gen/*/Tsunami_Landslide.txt", WEDGE},
    {"gen-synthetic/*/expected/Tsunami_Landslide.txt", WEDGE},
};

/* Reads `text` as `kind` and writes it again into out. */
static enum sph_status rewrite(enum kind kind, const char *text, size_t len, const char *name,
                               struct strbuf *out, struct sph_err *err)
{
    enum sph_status st = SPH_OK;
    switch (kind) {
    case INDAT: {
        struct sph_indat d;
        if (!(st = io_indat_read(text, len, name, &d, err)))
            io_indat_write(out, &d);
        break;
    }
    case PART: {
        struct io_part p;
        if (!(st = io_part_read(text, len, name, -1, 0x7c, &p, err))) {
            struct io_col c[IO_PART_NCOL];
            for (int k = 0; k < IO_PART_NCOL; k++)
                c[k] = (struct io_col){.d = p.col[k]};
            io_part_write(out, p.n, c, NULL);
            io_part_free(&p);
        }
        break;
    }
    case MATLABIN: {
        struct sph_matlabin m;
        if (!(st = io_matlabin_read(text, len, name, &m, err)))
            io_matlabin_write(out, &m);
        break;
    }
    case DT: {
        struct sph_dt_row *rows;
        size_t n;
        if (!(st = io_dt_read(text, len, name, &rows, &n, err))) {
            io_dt_header(out);
            for (size_t i = 0; i < n; i++)
                io_dt_row(out, &rows[i]);
            free(rows);
        }
        break;
    }
    case ENERGY: {
        struct sph_energy_row *rows;
        size_t n;
        if (!(st = io_energy_read(text, len, name, &rows, &n, err))) {
            for (size_t i = 0; i < n; i++)
                io_energy_row(out, &rows[i]);
            free(rows);
        }
        break;
    }
    case RESTART: {
        struct sph_restart r;
        if (!(st = io_restart_read(text, len, name, &r, err)))
            io_restart_write(out, &r);
        break;
    }
    case NORMALS: {
        struct sph_normal *rows;
        size_t n;
        if (!(st = io_normals_read(text, len, name, -1, &rows, &n, err))) {
            io_normals_write(out, rows, n);
            free(rows);
        }
        break;
    }
    case GATE: {
        struct sph_gate_file g;
        if (!(st = io_gate_read(text, len, name, &g, err))) {
            io_gate_write(out, &g);
            io_gate_free(&g);
        }
        break;
    }
    case OBSTACLE: {
        struct sph_obstacle_file o;
        if (!(st = io_obstacle_read(text, len, name, &o, err))) {
            io_obstacle_write(out, &o);
            io_obstacle_free(&o);
        }
        break;
    }
    case WAVEMAKER: {
        struct sph_wavemaker_file w;
        if (!(st = io_wavemaker_read(text, len, name, &w, err))) {
            io_wavemaker_write(out, &w);
            io_wavemaker_free(&w);
        }
        break;
    }
    case BODIES: {
        struct sph_bodies_file b;
        if (!(st = io_bodies_read(text, len, name, &b, err))) {
            io_bodies_write(out, &b);
            io_bodies_free(&b);
        }
        break;
    }
    case WEDGE: {
        struct sph_wedge_file w;
        if (!(st = io_wedge_read(text, len, name, &w, err)))
            io_wedge_write(out, &w);
        break;
    }
    }
    return st;
}

/* The generator's IPART holds Infinity/NaN for the ideal-gas case, and a
 * legacy run that crashed left an empty obstacle file: the readers refuse
 * both by design. */
static int expected_refusal(const char *path)
{
    return strstr(path, "t11a_eos2/expected/IPART") || strstr(path, "t21j_eof/expected/obstacle");
}

/* Hand-edited files: they must read, but are not in the legacy layout. */
static int hand_edited(const char *path) { return strstr(path, "Case1-trace/INDAT") != NULL; }

int main(void)
{
    const char *dir = legacy_dir();
    if (!dir) {
        printf("SKIP: SPH_LEGACY_DIR is not set and ../shared/legacy was not found\n");
        return SKIP_CODE;
    }
    int nfiles = 0;
    for (size_t f = 0; f < sizeof files / sizeof files[0]; f++) {
        char pat[4096];
        snprintf(pat, sizeof pat, "%s/%s", dir, files[f].pattern);
        glob_t gl;
        if (glob(pat, 0, NULL, &gl) != 0) {
            fprintf(stderr, "no file matches %s\n", pat);
            check_failures++;
            continue;
        }
        for (size_t i = 0; i < gl.gl_pathc; i++) {
            const char *path = gl.gl_pathv[i];
            char *text;
            size_t len;
            struct sph_err err;
            if (sph_read_file(path, &text, &len, &err)) {
                fprintf(stderr, "%s\n", err.msg);
                check_failures++;
                continue;
            }
            struct strbuf out;
            sb_init(&out);
            enum sph_status st = rewrite(files[f].kind, text, len, path, &out, &err);
            if (expected_refusal(path)) {
                if (st == SPH_OK) {
                    fprintf(stderr, "%s: a broken file was accepted\n", path);
                    check_failures++;
                }
            } else if (st) {
                fprintf(stderr, "read failed: %s\n", err.msg);
                check_failures++;
            } else if (!hand_edited(path) && (out.len != len || (len && memcmp(out.data, text, len) != 0))) {
                size_t k = 0;
                int line = 1;
                while (k < len && k < out.len && out.data[k] == text[k])
                    line += text[k++] == '\n';
                fprintf(stderr, "%s: rewritten text differs from line %d\n", path, line);
                check_failures++;
            }
            nfiles++;
            sb_free(&out);
            free(text);
        }
        globfree(&gl);
    }
    printf("%d legacy files read and rewritten\n", nfiles);
    CHECK(nfiles > 100);
    return check_summary("test_formats_legacy");
}
