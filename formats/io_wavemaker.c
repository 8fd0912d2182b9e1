#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "io_objects.h"

static void line_i(struct strbuf *sb, int v)
{
    ftn_li(sb, v);
    sb_putc(sb, '\n');
}

static void line_r(struct strbuf *sb, float v)
{
    ftn_lr4(sb, v);
    sb_putc(sb, '\n');
}

void io_wavemaker_write(struct strbuf *sb, const struct sph_wavemaker_file *w)
{
    line_i(sb, w->flag);
    if (!w->present)
        return;
    line_i(sb, w->type);
    line_i(sb, w->first);
    line_i(sb, w->last);
    line_r(sb, w->x_centre);
    line_r(sb, w->x_start);
    line_r(sb, w->swl);
    line_r(sb, w->flap_length);
    line_r(sb, w->stroke);
    line_r(sb, w->t_start);
    ftn_lc(sb, w->file_name, 40);
    sb_putc(sb, '\n');
    line_i(sb, w->nfreq);
    for (int i = 0; i < w->nfreq; i++) {
        line_r(sb, w->freq[i].amplitude);
        line_r(sb, w->freq[i].period);
        line_r(sb, w->freq[i].phase);
        line_r(sb, w->freq[i].t_initial);
    }
}

void io_wavemaker_free(struct sph_wavemaker_file *w)
{
    free(w->freq);
    memset(w, 0, sizeof *w);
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
    w->present = 1;
    if ((st = ld_line_int(&r, "i_paddleType", &w->type, err)) ||
        (st = ld_line_int(&r, "nwavemaker_ini", &w->first, err)) ||
        (st = ld_line_int(&r, "nwavemaker_end", &w->last, err)) ||
        (st = ld_line_f32(&r, "X_PaddleCentre", &w->x_centre, err)) ||
        (st = ld_line_f32(&r, "X_PaddleStart", &w->x_start, err)) ||
        (st = ld_line_f32(&r, "paddle_SWL", &w->swl, err)) ||
        (st = ld_line_f32(&r, "flap_length", &w->flap_length, err)) ||
        (st = ld_line_f32(&r, "stroke", &w->stroke, err)) ||
        (st = ld_line_f32(&r, "twavemaker", &w->t_start, err)))
        goto fail;
    ld_begin(&r);
    if ((st = ld_char(&r, "paddle_fileName", w->file_name, sizeof w->file_name, err)))
        goto fail;
    ld_end(&r);
    if ((st = ld_line_int(&r, "Nfreq", &w->nfreq, err)))
        goto fail;
    if (w->nfreq < 0) {
        st = sph_fail(err, SPH_EINPUT, "%s:%d: Nfreq: expected a count >= 0, got %d", name,
                      r.line - 1, w->nfreq);
        goto fail;
    }
    if (w->nfreq > 0) {
        w->freq = calloc((size_t)w->nfreq, sizeof *w->freq);
        if (!w->freq) {
            io_wavemaker_free(w);
            return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
        }
    }
    for (int i = 0; i < w->nfreq; i++) {
        struct sph_wave_component *c = &w->freq[i];
        if ((st = ld_line_f32(&r, "A_wavemaker", &c->amplitude, err)) ||
            (st = ld_line_f32(&r, "Period", &c->period, err)) ||
            (st = ld_line_f32(&r, "Phase", &c->phase, err)) ||
            (st = ld_line_f32(&r, "twinitial", &c->t_initial, err)))
            goto fail;
    }
    return SPH_OK;
fail:
    io_wavemaker_free(w);
    return st;
}
