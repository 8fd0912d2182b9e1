#include "ld_reader.h"

#include <limits.h>
#include <string.h>

#include "ftn_number.h"
#include "sph_quote.h"

enum item { ITEM_VALUE, ITEM_NULL, ITEM_EOF };

/* Line numbers stop at INT_MAX (a text of 2^31 lines) instead of
 * overflowing. */
static void next_line(struct ld_reader *r)
{
    if (r->line < INT_MAX)
        r->line++;
}

void ld_init(struct ld_reader *r, const char *name, const char *text, size_t len)
{
    memset(r, 0, sizeof *r);
    r->name = name;
    r->text = text;
    r->len = len;
    r->line = 1;
}

void ld_begin(struct ld_reader *r)
{
    r->slash = 0;
    r->rep_left = 0;
    r->kept = 0;
    r->read_line = 0;
}

void ld_end(struct ld_reader *r)
{
    /* a read always consumes its record: skip to the start of the next line
     * (also when the file ends without a newline) */
    while (r->pos < r->len && r->text[r->pos] != '\n')
        r->pos++;
    if (r->pos < r->len)
        r->pos++;
    next_line(r);
    r->slash = 0;
    r->rep_left = 0;
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

static int is_term(char c) { return is_blank(c) || c == '\n' || c == ',' || c == '/'; }

static void skip_blanks(struct ld_reader *r)
{
    while (r->pos < r->len && is_blank(r->text[r->pos]))
        r->pos++;
}

/* After a value: blanks, then at most one comma, belong to its separator. */
static void skip_separator(struct ld_reader *r)
{
    skip_blanks(r);
    if (r->pos < r->len && r->text[r->pos] == ',')
        r->pos++;
}

int ld_at_eof(struct ld_reader *r)
{
    size_t p = r->pos;
    while (p < r->len && (is_blank(r->text[p]) || r->text[p] == '\n'))
        p++;
    return p >= r->len;
}

/* Next item of the current read. Quoted strings are only recognised when
 * `quoted_ok` (character variables). */
static enum item next_item(struct ld_reader *r, const char **tok, size_t *n, int quoted_ok)
{
    if (r->slash)
        return ITEM_NULL;
    if (r->rep_left > 0) {
        r->rep_left--;
        r->item_line = r->rep_line;
        *tok = r->rep_tok;
        *n = r->rep_len;
        return r->rep_len ? ITEM_VALUE : ITEM_NULL;
    }
    for (;;) {
        skip_blanks(r);
        if (r->pos >= r->len)
            return ITEM_EOF;
        if (r->text[r->pos] == '\n') {
            r->pos++;
            next_line(r);
            continue;
        }
        break;
    }
    r->item_line = r->line;
    if (!r->read_line)
        r->read_line = r->line;
    char c = r->text[r->pos];
    if (c == ',') {
        r->pos++;
        return ITEM_NULL;
    }
    if (c == '/') {
        r->pos++;
        r->slash = 1;
        return ITEM_NULL;
    }
    size_t start = r->pos;
    if (quoted_ok && (c == '\'' || c == '"')) {
        /* the token includes the quotes; ld_char unquotes it */
        r->pos++;
        while (r->pos < r->len && r->text[r->pos] != '\n') {
            if (r->text[r->pos] == c) {
                if (r->pos + 1 < r->len && r->text[r->pos + 1] == c) {
                    r->pos += 2;
                    continue;
                }
                r->pos++;
                break;
            }
            r->pos++;
        }
    } else {
        while (r->pos < r->len && !is_term(r->text[r->pos]))
            r->pos++;
    }
    *tok = r->text + start;
    *n = r->pos - start;
    skip_separator(r);
    /* r*c and r* repeat counts */
    size_t k = 0;
    while (k < *n && (*tok)[k] >= '0' && (*tok)[k] <= '9')
        k++;
    if (k > 0 && k < *n && (*tok)[k] == '*') {
        int count;
        if (ftn_parse_int(*tok, k, &count) == 0 && count > 0) {
            r->rep_tok = *tok + k + 1;
            r->rep_len = *n - k - 1;
            r->rep_line = r->item_line;
            r->rep_left = count - 1;
            *tok = r->rep_tok;
            *n = r->rep_len;
            return *n ? ITEM_VALUE : ITEM_NULL;
        }
    }
    return ITEM_VALUE;
}

static enum sph_status report(struct ld_reader *r, const char *field, const char *what,
                           enum item it, const char *tok, size_t n, struct sph_err *err)
{
    if (it == ITEM_EOF)
        return sph_fail(err, SPH_EINPUT, "%s:%d: %s: expected %s, got end of file", r->name,
                        r->line, field, what);
    char q[SPH_QUOTE_CAP]; /* the token may be any bytes: a binary file */
    return sph_fail(err, SPH_EINPUT, "%s:%d: %s: expected %s, got '%s'", r->name, r->item_line,
                    field, what, sph_quote(q, sizeof q, tok, n));
}

enum kind { K_INT, K_F32, K_F64 };

/* One numeric variable: a null value keeps it, anything else must parse. */
static enum sph_status get_number(struct ld_reader *r, const char *field, enum kind k, void *v,
                                  struct sph_err *err)
{
    const char *tok = NULL;
    size_t n = 0;
    enum item it = next_item(r, &tok, &n, 0);
    if (it == ITEM_NULL) {
        r->kept++;
        return SPH_OK;
    }
    int bad = it == ITEM_EOF;
    if (!bad)
        bad = k == K_INT ? ftn_parse_int(tok, n, v)
              : k == K_F32 ? ftn_parse_f32(tok, n, v)
                           : ftn_parse_f64(tok, n, v);
    if (bad)
        return report(r, field, k == K_INT ? "an integer" : "a real number", it, tok, n, err);
    return SPH_OK;
}

enum sph_status ld_int(struct ld_reader *r, const char *field, int *v, struct sph_err *err)
{
    return get_number(r, field, K_INT, v, err);
}

enum sph_status ld_f32(struct ld_reader *r, const char *field, float *v, struct sph_err *err)
{
    return get_number(r, field, K_F32, v, err);
}

enum sph_status ld_f64(struct ld_reader *r, const char *field, double *v, struct sph_err *err)
{
    return get_number(r, field, K_F64, v, err);
}

enum sph_status ld_char(struct ld_reader *r, const char *field, char *v, size_t cap,
                        struct sph_err *err)
{
    const char *tok = NULL;
    size_t n = 0;
    enum item it = next_item(r, &tok, &n, 1);
    if (it == ITEM_NULL) {
        r->kept++;
        return SPH_OK;
    }
    if (it == ITEM_EOF)
        return report(r, field, "a file name", it, tok, n, err);
    size_t k = 0;
    if (n >= 1 && (tok[0] == '\'' || tok[0] == '"')) {
        char q = tok[0];
        for (size_t i = 1; i < n && k + 1 < cap; i++) {
            if (tok[i] == q) {
                if (i + 1 < n && tok[i + 1] == q)
                    i++;
                else
                    break;
            }
            v[k++] = tok[i];
        }
    } else {
        for (size_t i = 0; i < n && k + 1 < cap; i++)
            v[k++] = tok[i];
    }
    v[k] = '\0';
    return SPH_OK;
}

enum sph_status ld_line_int(struct ld_reader *r, const char *field, int *v, struct sph_err *err)
{
    ld_begin(r);
    enum sph_status st = ld_int(r, field, v, err);
    return st ? st : (ld_end(r), SPH_OK);
}

enum sph_status ld_line_f32(struct ld_reader *r, const char *field, float *v, struct sph_err *err)
{
    ld_begin(r);
    enum sph_status st = ld_f32(r, field, v, err);
    return st ? st : (ld_end(r), SPH_OK);
}

enum sph_status ld_line_f64(struct ld_reader *r, const char *field, double *v, struct sph_err *err)
{
    ld_begin(r);
    enum sph_status st = ld_f64(r, field, v, err);
    return st ? st : (ld_end(r), SPH_OK);
}
