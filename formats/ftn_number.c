#include "ftn_number.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static void put_blanks(struct strbuf *sb, int n)
{
    while (n-- > 0)
        sb_putc(sb, ' ');
}

static void put_rjust(struct strbuf *sb, const char *s, int w)
{
    int n = (int)strlen(s);
    if (n > w) {
        for (int i = 0; i < w; i++)
            sb_putc(sb, '*');
        return;
    }
    put_blanks(sb, w - n);
    sb_append(sb, s, (size_t)n);
}

/* Splits "%.*e" output "d.ddde+XX" into its exponent; returns the exponent. */
static int exp_of(const char *e_text)
{
    const char *e = strchr(e_text, 'e');
    if (!e)
        e = strchr(e_text, 'E');
    return e ? atoi(e + 1) : 0;
}

static int nonfinite_text(double v, char *out)
{
    if (isnan(v)) {
        strcpy(out, "NaN");
        return 1;
    }
    if (isinf(v)) {
        strcpy(out, v < 0 ? "-Infinity" : "Infinity");
        return 1;
    }
    return 0;
}

/* gfortran list-directed REAL: `sig` significant digits; fixed form when the
 * decimal exponent E (after rounding) is in [-1, sig-1], right-justified in
 * fwidth and followed by `trail` blanks; otherwise d.dddE+XX with expdig
 * exponent digits, right-justified in fwidth + trail. */
static void list_real(struct strbuf *sb, double v, int sig, int fwidth, int trail, int expdig)
{
    char s[128];
    sb_putc(sb, ' ');
    if (nonfinite_text(v, s)) {
        put_rjust(sb, s, fwidth + trail);
        return;
    }
    if (v == 0.0) {
        int k = 0;
        if (signbit(v))
            s[k++] = '-';
        s[k++] = '0';
        s[k++] = '.';
        for (int i = 0; i < sig - 1; i++)
            s[k++] = '0';
        s[k] = '\0';
        put_rjust(sb, s, fwidth);
        put_blanks(sb, trail);
        return;
    }
    char e[64];
    snprintf(e, sizeof e, "%.*e", sig - 1, v);
    int ex = exp_of(e);
    if (ex >= -1 && ex <= sig - 1) {
        snprintf(s, sizeof s, "%#.*f", sig - 1 - ex, v);
        put_rjust(sb, s, fwidth);
        put_blanks(sb, trail);
        return;
    }
    char *ep = strchr(e, 'e');
    *ep = '\0';
    snprintf(s, sizeof s, "%sE%c%0*d", e, ex < 0 ? '-' : '+', expdig, ex < 0 ? -ex : ex);
    put_rjust(sb, s, fwidth + trail);
}

void ftn_li(struct strbuf *sb, long v) { sb_printf(sb, "%12ld", v); }

void ftn_lr4(struct strbuf *sb, float v) { list_real(sb, (double)v, 9, 12, 4, 2); }

void ftn_lr8(struct strbuf *sb, double v) { list_real(sb, v, 17, 20, 5, 3); }

void ftn_li_line(struct strbuf *sb, long v)
{
    ftn_li(sb, v);
    sb_putc(sb, '\n');
}

void ftn_lr4_line(struct strbuf *sb, float v)
{
    ftn_lr4(sb, v);
    sb_putc(sb, '\n');
}

void ftn_lr8_line(struct strbuf *sb, double v)
{
    ftn_lr8(sb, v);
    sb_putc(sb, '\n');
}

void ftn_lc(struct strbuf *sb, const char *s, int len)
{
    sb_putc(sb, ' ');
    int n = (int)strlen(s);
    if (n > len)
        n = len;
    sb_append(sb, s, (size_t)n);
    put_blanks(sb, len - n);
}

void ftn_e(struct strbuf *sb, double v, int w, int d)
{
    char s[160];
    if (nonfinite_text(v, s)) {
        put_rjust(sb, s, w);
        return;
    }
    int k = 0;
    if (signbit(v))
        s[k++] = '-';
    s[k++] = '0';
    s[k++] = '.';
    int ex = 0;
    if (v == 0.0) {
        for (int i = 0; i < d; i++)
            s[k++] = '0';
    } else {
        char e[64];
        snprintf(e, sizeof e, "%.*e", d - 1, fabs(v));
        s[k++] = e[0];
        for (int i = 0; i < d - 1; i++)
            s[k++] = e[2 + i];
        ex = exp_of(e) + 1;
    }
    int aex = ex < 0 ? -ex : ex;
    if (aex <= 99)
        snprintf(s + k, sizeof s - (size_t)k, "E%c%02d", ex < 0 ? '-' : '+', aex);
    else
        snprintf(s + k, sizeof s - (size_t)k, "%c%03d", ex < 0 ? '-' : '+', aex);
    put_rjust(sb, s, w);
}

void ftn_es(struct strbuf *sb, double v, int w, int d)
{
    char s[160];
    if (nonfinite_text(v, s)) {
        put_rjust(sb, s, w);
        return;
    }
    char e[64];
    snprintf(e, sizeof e, "%.*E", d, v);
    char *ep = strchr(e, 'E');
    int ex = atoi(ep + 1);
    int aex = ex < 0 ? -ex : ex;
    *ep = '\0';
    if (aex <= 99)
        snprintf(s, sizeof s, "%sE%c%02d", e, ex < 0 ? '-' : '+', aex);
    else
        snprintf(s, sizeof s, "%s%c%03d", e, ex < 0 ? '-' : '+', aex);
    put_rjust(sb, s, w);
}

void ftn_i(struct strbuf *sb, long v, int w)
{
    char s[32];
    snprintf(s, sizeof s, "%ld", v);
    put_rjust(sb, s, w);
}

int ftn_parse_int(const char *s, size_t n, int *out)
{
    size_t i = 0;
    if (n == 0)
        return -1;
    if (s[0] == '+' || s[0] == '-')
        i = 1;
    if (i == n)
        return -1;
    long long v = 0;
    for (size_t k = i; k < n; k++) {
        if (!isdigit((unsigned char)s[k]))
            return -1;
        v = v * 10 + (s[k] - '0');
        if (v > (long long)INT_MAX + 1)
            return -1;
    }
    if (s[0] == '-')
        v = -v;
    if (v > INT_MAX || v < INT_MIN)
        return -1;
    *out = (int)v;
    return 0;
}

/* Rewrites a Fortran real into C syntax in buf; returns 0 if it is valid. */
static int real_to_c(const char *s, size_t n, char *buf, size_t cap)
{
    size_t i = 0, k = 0;
    if (n + 3 >= cap)
        return -1;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        buf[k++] = s[i++];
    /* Infinity / NaN, as gfortran writes and reads them */
    size_t rest = n - i;
    if (rest >= 3 && (strncasecmp(s + i, "inf", 3) == 0 || strncasecmp(s + i, "nan", 3) == 0)) {
        if (!(rest == 3 || (rest == 8 && strncasecmp(s + i, "infinity", 8) == 0)))
            return -1;
        memcpy(buf + k, s + i, rest);
        buf[k + rest] = '\0';
        return 0;
    }
    size_t digits = 0;
    while (i < n && isdigit((unsigned char)s[i])) {
        buf[k++] = s[i++];
        digits++;
    }
    if (i < n && s[i] == '.') {
        buf[k++] = s[i++];
        while (i < n && isdigit((unsigned char)s[i])) {
            buf[k++] = s[i++];
            digits++;
        }
    }
    if (digits == 0)
        return -1;
    if (i < n) {
        char c = s[i];
        if (c == 'e' || c == 'E' || c == 'd' || c == 'D' || c == 'q' || c == 'Q')
            i++;
        else if (c != '+' && c != '-')
            return -1;
        buf[k++] = 'e';
        if (i < n && (s[i] == '+' || s[i] == '-'))
            buf[k++] = s[i++];
        size_t ed = 0;
        while (i < n && isdigit((unsigned char)s[i])) {
            buf[k++] = s[i++];
            ed++;
        }
        if (ed == 0 || i != n)
            return -1;
    }
    buf[k] = '\0';
    return 0;
}

int ftn_parse_f32(const char *s, size_t n, float *out)
{
    char buf[128];
    if (real_to_c(s, n, buf, sizeof buf))
        return -1;
    errno = 0;
    char *end;
    float v = strtof(buf, &end);
    if (*end != '\0')
        return -1;
    *out = v; /* overflow gives +-Inf, as gfortran does */
    return 0;
}

int ftn_parse_f64(const char *s, size_t n, double *out)
{
    char buf[128];
    if (real_to_c(s, n, buf, sizeof buf))
        return -1;
    char *end;
    double v = strtod(buf, &end);
    if (*end != '\0')
        return -1;
    *out = v;
    return 0;
}
