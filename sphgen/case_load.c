/* The files a case uses by name only (INI_POS_VEL, the paddles' and the
 * wedge's motion files): the legacy opens them in the current directory;
 * sphgen looks there and then beside the case file, and says which it
 * read. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case.h"
#include "fileio.h"
#include "io_paddle_motion.h"
#include "io_wedge_motion.h"
#include "sph_quote.h"

/* The path of name: in the current directory, else in the case file's
 * directory; 0 when found. */
static int find(const char *name, const char *case_path, char *path, size_t cap, char *tried,
                size_t tried_cap)
{
    snprintf(path, cap, "%s", name);
    snprintf(tried, tried_cap, "the current directory");
    if (access(path, F_OK) == 0)
        return 0;
    const char *slash = case_path ? strrchr(case_path, '/') : NULL;
    if (slash) {
        int dirlen = (int)(slash - case_path);
        snprintf(path, cap, "%.*s/%s", dirlen, case_path, name);
        snprintf(tried, tried_cap, "the current directory nor in %.*s", dirlen, case_path);
        if (access(path, F_OK) == 0)
            return 0;
    }
    return -1;
}

static enum sph_status load(const char *name, const char *case_path, int line, const char *what,
                            const struct sph_case *c, char *path, size_t cap, char **text,
                            size_t *len, FILE *notes, struct sph_err *err)
{
    char tried[4200], q[160];
    sph_quote(q, sizeof q, name, strlen(name));
    if (find(name, case_path, path, cap, tried, sizeof tried))
        return sph_fail(err, SPH_EINPUT, "%s:%d: %s '%s' not found in %s", c->source, line, what, q,
                        tried);
    enum sph_status st = sph_read_file(path, text, len, err);
    if (st)
        return SPH_EINPUT; /* the reader's message names the file */
    if (notes)
        fprintf(notes, "%s:%d: note: %s read from %s\n", c->source, line, what, path);
    return SPH_OK;
}

/* keeps text (taken over) as a copy of file name for the run directory;
 * a name with a directory part stays where it is (the solver reads it
 * relative to the run directory, as the user wrote it) */
static enum sph_status carry(struct sph_case *c, const char *name, char *text, size_t len,
                             struct sph_err *err)
{
    int skip = strchr(name, '/') != NULL || strlen(name) >= sizeof c->carried.v[0].name;
    for (size_t i = 0; !skip && i < c->carried.n; i++)
        skip = !strcmp(c->carried.v[i].name, name);
    if (skip) {
        free(text);
        return SPH_OK;
    }
    struct case_carried *k = CASE_PUSH(c->carried);
    if (!k) {
        free(text);
        return sph_fail(err, SPH_EFAIL, "out of memory");
    }
    snprintf(k->name, sizeof k->name, "%s", name);
    k->text = text;
    k->len = len;
    return SPH_OK;
}

enum sph_status case_load_files(struct sph_case *c, const char *case_path, FILE *notes,
                                struct sph_err *err)
{
    char path[4096];
    char *text = NULL;
    size_t len = 0;
    enum sph_status st;
    if (c->geometry == GEOM_EXTERNAL) {
        if ((st = load("INI_POS_VEL", case_path, c->line.geometry,
                       "the external geometry's particle file", c, c->external_path,
                       sizeof c->external_path, &text, &len, notes, err)))
            return st;
        st = io_ini_pos_vel_read(text, len, c->external_path, &c->external, err);
        free(text);
        if (st)
            return st;
        /* the file sets the spacing and the lattice */
        c->dx = c->external.dx;
        c->dz = c->external.dz;
        c->lattice = c->external.lattice;
    }
    for (size_t i = 0; i < c->wavemakers.n; i++) {
        struct case_wavemaker *w = &c->wavemakers.v[i];
        if (w->type != 3)
            continue;
        if ((st = load(w->file_name, case_path, w->line, "the paddle motion file", c, path,
                       sizeof path, &text, &len, notes, err)))
            return st;
        struct sph_paddle_motion m;
        st = io_paddle_motion_read(text, len, path, &m, err);
        if (st) {
            free(text);
            return st;
        }
        w->x_start_file = m.x[0]; /* the paddle starts where the motion does */
        io_paddle_motion_free(&m);
        if ((st = carry(c, w->file_name, text, len, err)))
            return st;
    }
    if (c->has_wedge) {
        const char *name = "Benchmark_4_run30.txt";
        char tried[4200];
        if (find(name, case_path, path, sizeof path, tried, sizeof tried)) {
            fprintf(stderr,
                    "sphgen: %s:%d: warning: the sliding wedge's motion table '%s' is not in %s; "
                    "sphsolve needs it in the run directory\n",
                    c->source, c->wedge.line, name, tried);
            return SPH_OK;
        }
        if (sph_read_file(path, &text, &len, err))
            return SPH_EINPUT;
        struct sph_wedge_motion m;
        if ((st = io_wedge_motion_read(text, len, path, &m, err))) {
            free(text);
            return st;
        }
        io_wedge_motion_free(&m);
        if (notes)
            fprintf(notes, "%s:%d: note: the wedge's motion table read from %s\n", c->source,
                    c->wedge.line, path);
        if ((st = carry(c, name, text, len, err)))
            return st;
    }
    return SPH_OK;
}
