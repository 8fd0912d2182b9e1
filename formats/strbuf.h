/* A growable text buffer: every writer formats into one, and files are
 * written from it in one piece (see outfiles.h). */
#ifndef SPH_STRBUF_H
#define SPH_STRBUF_H

#include <stddef.h>

#include "sph_error.h"

struct strbuf {
    char *data;
    size_t len;
    size_t cap;
    int oom; /* set once an allocation failed; later appends are no-ops */
};

void sb_init(struct strbuf *sb);
void sb_free(struct strbuf *sb);
void sb_clear(struct strbuf *sb);
void sb_append(struct strbuf *sb, const char *s, size_t n);
void sb_puts(struct strbuf *sb, const char *s);
void sb_putc(struct strbuf *sb, char c);
void sb_printf(struct strbuf *sb, const char *fmt, ...) SPH_PRINTF(2, 3);
/* Reserves room for n more bytes; returns a pointer to them or NULL. */
char *sb_reserve(struct strbuf *sb, size_t n);

#endif
