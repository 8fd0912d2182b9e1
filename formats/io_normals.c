#include "io_normals.h"

#include <stdlib.h>
#include <string.h>

#include "ftn_number.h"

void io_normals_write(struct strbuf *sb, const struct sph_normal *rows, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        const struct sph_normal *r = &rows[i];
        ftn_e(sb, r->xn, 16, 8);
        sb_putc(sb, ' ');
        ftn_e(sb, r->zn, 16, 8);
        sb_putc(sb, ' ');
        const int ints[4] = {r->index, r->rank, r->prev, r->next};
        for (int k = 0; k < 4; k++) {
            ftn_i(sb, ints[k], 6);
            sb_putc(sb, ' ');
        }
        ftn_e(sb, r->x, 16, 8);
        sb_putc(sb, ' ');
        ftn_e(sb, r->z, 16, 8);
        sb_puts(sb, " \n");
    }
}

enum sph_status io_normals_read(const char *text, size_t len, const char *name, long expect_n,
                                struct sph_normal **rows, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    ld_init(&r, name, text, len);
    *rows = NULL;
    *n = 0;
    size_t cap = 0;
    while (expect_n < 0 ? !ld_at_eof(&r) : *n < (size_t)expect_n) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 256;
            struct sph_normal *p = realloc(*rows, cap * sizeof **rows);
            if (!p) {
                free(*rows);
                *rows = NULL;
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            *rows = p;
        }
        struct sph_normal *row = &(*rows)[*n];
        memset(row, 0, sizeof *row);
        enum sph_status st;
        ld_begin(&r);
        if ((st = ld_f32(&r, "xnb", &row->xn, err)) || (st = ld_f32(&r, "znb", &row->zn, err)) ||
            (st = ld_int(&r, "index", &row->index, err)) ||
            (st = ld_int(&r, "rank", &row->rank, err)) ||
            (st = ld_int(&r, "previous", &row->prev, err)) ||
            (st = ld_int(&r, "next", &row->next, err)) || (st = ld_f32(&r, "x", &row->x, err)) ||
            (st = ld_f32(&r, "z", &row->z, err))) {
            free(*rows);
            *rows = NULL;
            *n = 0;
            return st;
        }
        ld_end(&r);
        (*n)++;
    }
    return SPH_OK;
}
