/* Wavemaker paddles (GENERATOR_SPEC.md §5.6, §4.6, §6.8): a column of
 * boundary particles at the paddle's start position, which for a flap
 * paddle leans with height. Each paddle's block is kept for the files. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gen.h"
#include "sph_array.h"

/* x of the paddle at height z (double, as the legacy's wavemaker) */
static double paddle_x(const struct gen *g, const struct case_wavemaker *w, double z)
{
    if (w->type == 2)
        return w->x_centre +
               0.5f * (1.0f + (z - w->swl) / (double)(w->flap_length + w->swl)) * g->stroke;
    if (w->type == 3)
        return w->x_start_file;
    return w->x_centre;
}

/* The block as the legacy writes it. The amplitudes are the legacy's one
 * array shared by every paddle: a flap paddle writes what an earlier
 * piston left there (0 when none). */
static int record_block(struct gen *g, const struct case_wavemaker *w, int first)
{
    struct sph_wavemaker_file *b = SPH_PUSH(g->paddles, g->npaddles, g->paddles_cap);
    if (!b)
        return -1;
    if (w->nfreq > 0 && !(b->freq = calloc((size_t)w->nfreq, sizeof *b->freq)))
        return -1;
    b->flag = 1;
    b->present = 1;
    b->type = w->type;
    b->first = first;
    b->last = (int)g->p.n;
    b->x_centre = w->x_centre;
    b->x_start = 0.5f * g->stroke;
    b->swl = w->type == 1 ? 0.0f : w->swl;
    b->flap_length = w->type == 2 ? w->flap_length : 0.0f;
    b->stroke = g->stroke;
    b->t_start = w->t_start;
    snprintf(b->file_name, sizeof b->file_name, "%s", w->type == 3 ? w->file_name : "noPaddleFileName");
    b->nfreq = w->nfreq;
    for (int n = 0; n < w->nfreq; n++) {
        b->freq[n].amplitude = (size_t)n < g->namp ? g->amp[n] : 0.0f;
        b->freq[n].period = w->freq[n].period;
        b->freq[n].phase = w->freq[n].phase;
        b->freq[n].t_initial = w->freq[n].t_initial;
    }
    return 0;
}

int gen_wavemaker(struct gen *g, const struct case_wavemaker *w)
{
    /* the stroke is the last one read, and stays from the previous paddle
     * when this one has no components; a piston's amplitudes replace the
     * shared array's first entries */
    for (int n = 0; n < w->nfreq; n++) {
        if (w->type == 1) {
            while ((size_t)n >= g->namp)
                if (!SPH_PUSH(g->amp, g->namp, g->amp_cap))
                    return -1;
            g->amp[n] = w->freq[n].amplitude;
            g->stroke = 2 * g->amp[n];
        } else {
            g->stroke = w->freq[n].stroke;
        }
    }
    const int first = (int)g->p.n + 1;
    const int lini = (int)lround(w->zmin / g->dz), lend = (int)lround(w->zmax / g->dz);
    if (g->c->boundary == 2) {
        /* the legacy leaves x unset for the first staggered particle when
         * ZMin lies on the grid; this takes the same row's x */
        double x = paddle_x(g, w, lini * g->dz);
        for (int k = lini; k <= lend; k++) {
            if (k * g->dz > w->zmin) {
                x = paddle_x(g, w, k * g->dz);
                if (!gen_emit(g, x, k * g->dz, 0, 0))
                    return -1;
            }
            if ((k + 0.5f) * g->dz <= w->zmax && !gen_emit(g, x + 0.5f * g->dx, (k + 0.5f) * g->dz, 0, 0))
                return -1;
        }
    } else if (g->c->boundary == 1) {
        for (int k = lini; k <= lend; k++) {
            int nn = gen_emit(g, paddle_x(g, w, k * g->dz), k * g->dz, 0, 0);
            if (!nn)
                return -1;
            gen_link_along(g, nn, k == lini, k == lend, 0);
        }
    }
    /* the fill's exclusion uses the last paddle's shape */
    g->last_paddle.type = w->type;
    g->last_paddle.x_centre = w->x_centre;
    g->last_paddle.swl = w->type == 1 ? 0.0f : w->swl;
    g->last_paddle.flap_length = w->type == 2 ? w->flap_length : 0.0f;
    g->last_paddle.stroke = g->stroke;
    if (w->type == 3)
        g->last_paddle.x_start_file = w->x_start_file;
    return record_block(g, w, first);
}
