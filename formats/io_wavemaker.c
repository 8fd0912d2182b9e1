#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"
#include "sph_array.h"

void io_wavemaker_write(struct strbuf *sb, const struct sph_wavemaker_file *w)
{
    ftn_li_line(sb, w->flag);
    if (w->present)
        io_wavemaker_write_block(sb, w);
}

void io_wavemakers_write(struct strbuf *sb, const struct sph_wavemaker_file *w, size_t n)
{
    ftn_li_line(sb, (long)n);
    for (size_t i = 0; i < n; i++)
        io_wavemaker_write_block(sb, &w[i]);
}

void io_wavemaker_write_block(struct strbuf *sb, const struct sph_wavemaker_file *w)
{
    ftn_li_line(sb, w->type);
    ftn_li_line(sb, w->first);
    ftn_li_line(sb, w->last);
    ftn_lr4_line(sb, w->x_centre);
    ftn_lr4_line(sb, w->x_start);
    ftn_lr4_line(sb, w->swl);
    ftn_lr4_line(sb, w->flap_length);
    ftn_lr4_line(sb, w->stroke);
    ftn_lr4_line(sb, w->t_start);
    ftn_lc(sb, w->file_name, 40);
    sb_putc(sb, '\n');
    ftn_li_line(sb, w->nfreq);
    for (int i = 0; i < w->nfreq; i++) {
        ftn_lr4_line(sb, w->freq[i].amplitude);
        ftn_lr4_line(sb, w->freq[i].period);
        ftn_lr4_line(sb, w->freq[i].phase);
        ftn_lr4_line(sb, w->freq[i].t_initial);
    }
}

void io_wavemaker_free(struct sph_wavemaker_file *w)
{
    free(w->freq);
    memset(w, 0, sizeof *w);
}

/* One paddle's block, from the reader's position; w->freq is freed on
 * failure. */
static enum sph_status read_block(struct ld_reader *r, const char *name,
                                  struct sph_wavemaker_file *w, struct sph_err *err)
{
    enum sph_status st;
    w->present = 1;
    if ((st = ld_line_int(r, "i_paddleType", &w->type, err)) ||
        (st = ld_line_int(r, "nwavemaker_ini", &w->first, err)) ||
        (st = ld_line_int(r, "nwavemaker_end", &w->last, err)) ||
        (st = ld_line_f32(r, "X_PaddleCentre", &w->x_centre, err)) ||
        (st = ld_line_f32(r, "X_PaddleStart", &w->x_start, err)) ||
        (st = ld_line_f32(r, "paddle_SWL", &w->swl, err)) ||
        (st = ld_line_f32(r, "flap_length", &w->flap_length, err)) ||
        (st = ld_line_f32(r, "stroke", &w->stroke, err)) ||
        (st = ld_line_f32(r, "twavemaker", &w->t_start, err)))
        return st;
    ld_begin(r);
    if ((st = ld_char(r, "paddle_fileName", w->file_name, sizeof w->file_name, err)))
        return st;
    ld_end(r);
    if ((st = ld_line_int(r, "Nfreq", &w->nfreq, err)))
        return st;
    if (w->nfreq < 0)
        return sph_fail(err, SPH_EINPUT, "%s:%d: Nfreq: expected a count >= 0, got %d", name,
                        r->line - 1, w->nfreq);
    /* the array grows with the components read, so that a count the file
     * does not hold fails at its end instead of allocating it */
    const int nfreq_line = r->line - 1;
    size_t n = 0, cap = 0;
    for (int i = 0; i < w->nfreq; i++) {
        if (ld_at_eof(r))
            return sph_fail(err, SPH_EINPUT,
                            "%s:%d: Nfreq: expected %d wave components (4 lines each) after it, "
                            "found %d",
                            name, nfreq_line, w->nfreq, i);
        struct sph_wave_component *c = SPH_PUSH(w->freq, n, cap);
        if (!c)
            return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
        if ((st = ld_line_f32(r, "A_wavemaker", &c->amplitude, err)) ||
            (st = ld_line_f32(r, "Period", &c->period, err)) ||
            (st = ld_line_f32(r, "Phase", &c->phase, err)) ||
            (st = ld_line_f32(r, "twinitial", &c->t_initial, err)))
            return st;
    }
    return SPH_OK;
}

enum sph_status io_wavemaker_read(const char *text, size_t len, const char *name,
                                  struct sph_wavemaker_file *w, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(w, 0, sizeof *w);
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "wavemaker flag", &w->flag, err)))
        return st;
    if (ld_at_eof(&r))
        return SPH_OK;
    if ((st = read_block(&r, name, w, err)))
        io_wavemaker_free(w);
    return st;
}

void io_wavemakers_free(struct sph_wavemaker_file *w, size_t n)
{
    for (size_t i = 0; i < n; i++)
        io_wavemaker_free(&w[i]);
    free(w);
}

enum sph_status io_wavemakers_read(const char *text, size_t len, const char *name,
                                   struct sph_wavemaker_file **w, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    int count = 0;
    size_t cap = 0;
    *w = NULL;
    *n = 0;
    ld_init(&r, name, text, len);
    if ((st = ld_line_int(&r, "number of paddles", &count, err)))
        return st;
    if (count < 0)
        return sph_fail(err, SPH_EINPUT, "%s:1: number of paddles: expected a count >= 0, got %d",
                        name, count);
    for (int i = 0; i < count; i++) {
        if (ld_at_eof(&r)) {
            st = sph_fail(err, SPH_EINPUT, "%s:1: number of paddles: expected %d paddle blocks, found %d",
                          name, count, i);
            break;
        }
        struct sph_wavemaker_file *b = SPH_PUSH(*w, *n, cap);
        if (!b) {
            st = sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            break;
        }
        b->flag = 1;
        if ((st = read_block(&r, name, b, err)))
            break;
    }
    if (st) {
        io_wavemakers_free(*w, *n);
        *w = NULL;
        *n = 0;
    }
    return st;
}
