#include "fields.h"

#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"
#include "sph_array.h"

static void *at(const struct io_field *f, const void *record)
{
    return (char *)record + f->offset;
}

double io_value(const struct io_field *f, const void *record)
{
    switch (f->type) {
    case IO_INT:
        return *(const int *)at(f, record);
    case IO_F32:
        return *(const float *)at(f, record);
    case IO_F64:
        return *(const double *)at(f, record);
    }
    return 0;
}

void io_put_value(struct strbuf *sb, const struct io_field *f, const void *record)
{
    double v = io_value(f, record);
    switch (f->fmt) {
    case IO_LI:
        ftn_li(sb, (long)v);
        break;
    case IO_LR4:
        ftn_lr4(sb, (float)v);
        break;
    case IO_LR8:
        ftn_lr8(sb, v);
        break;
    case IO_ES13_7:
        ftn_es(sb, v, 13, 7);
        break;
    case IO_E16_8:
        ftn_e(sb, v, 16, 8);
        break;
    }
}

void io_put_lines(struct strbuf *sb, const struct io_field *fields, size_t n, const void *record)
{
    for (size_t i = 0; i < n; i++) {
        io_put_value(sb, &fields[i], record);
        sb_putc(sb, '\n');
    }
}

enum sph_status io_get_value(struct ld_reader *r, const struct io_field *f, void *record,
                             struct sph_err *err)
{
    switch (f->type) {
    case IO_INT:
        return ld_int(r, f->key, (int *)at(f, record), err);
    case IO_F32:
        return ld_f32(r, f->key, (float *)at(f, record), err);
    case IO_F64:
        return ld_f64(r, f->key, (double *)at(f, record), err);
    }
    return SPH_OK;
}

enum sph_status io_get_lines(struct ld_reader *r, const struct io_field *fields, size_t n,
                             void *record, int *lines, struct sph_err *err)
{
    for (size_t i = 0; i < n; i++) {
        ld_begin(r);
        enum sph_status st = io_get_value(r, &fields[i], record, err);
        if (st)
            return st;
        if (lines)
            lines[i] = r->read_line ? r->read_line : r->item_line;
        ld_end(r);
    }
    return SPH_OK;
}

void io_put_row(struct strbuf *sb, const struct io_field *fields, size_t n, const void *record)
{
    for (size_t i = 0; i < n; i++)
        io_put_value(sb, &fields[i], record);
    sb_putc(sb, '\n');
}

enum sph_status io_get_rows(struct ld_reader *r, const struct io_field *fields, size_t n,
                            size_t row_size, void **rows, size_t *nrows, struct sph_err *err)
{
    char *v = NULL;
    size_t cap = 0;
    *nrows = 0;
    while (!ld_at_eof(r)) {
        void *row = sph_array_push(&v, nrows, &cap, row_size);
        if (!row) {
            free(v);
            *nrows = 0;
            return sph_fail(err, SPH_EFAIL, "%s: out of memory", r->name);
        }
        ld_begin(r);
        for (size_t i = 0; i < n; i++) {
            enum sph_status st = io_get_value(r, &fields[i], row, err);
            if (st) {
                free(v);
                *nrows = 0;
                return st;
            }
        }
        ld_end(r);
    }
    *rows = v;
    return SPH_OK;
}

enum sph_status io_read_line_file(const char *text, size_t len, const char *name,
                                  const struct io_field *fields, size_t n, void *record,
                                  size_t record_size, int *lines, struct sph_err *err)
{
    struct ld_reader r;
    memset(record, 0, record_size);
    ld_init(&r, name, text, len);
    return io_get_lines(&r, fields, n, record, lines, err);
}
