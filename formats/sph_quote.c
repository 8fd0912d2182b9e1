#include "sph_quote.h"

#include <stdio.h>
#include <string.h>

/* The code point of the UTF-8 sequence at s[0, n), and its length in *len;
 * -1 (and *len = 1) when s does not start a valid, shortest-form sequence
 * of a scalar value. */
static long utf8_next(const unsigned char *s, size_t n, size_t *len)
{
    *len = 1;
    unsigned c = s[0];
    if (c < 0x80)
        return c;
    size_t k;
    unsigned lo = 0x80, hi = 0xBF; /* the range of the second byte */
    long cp;
    if (c >= 0xC2 && c <= 0xDF) {
        k = 2, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        k = 3, cp = c & 0x0F;
        if (c == 0xE0)
            lo = 0xA0; /* overlong */
        if (c == 0xED)
            hi = 0x9F; /* surrogates */
    } else if (c >= 0xF0 && c <= 0xF4) {
        k = 4, cp = c & 0x07;
        if (c == 0xF0)
            lo = 0x90; /* overlong */
        if (c == 0xF4)
            hi = 0x8F; /* above U+10FFFF */
    } else {
        return -1;
    }
    if (n < k || s[1] < lo || s[1] > hi)
        return -1;
    for (size_t i = 1; i < k; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return -1;
        cp = (cp << 6) | (s[i] & 0x3F);
    }
    *len = k;
    return cp;
}

/* Code points a terminal would act on instead of showing. */
static int needs_escape(long cp)
{
    return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp <= 0x9F) || cp == 0x200E ||
           cp == 0x200F || cp == 0x2028 || cp == 0x2029 || (cp >= 0x202A && cp <= 0x202E) ||
           (cp >= 0x2066 && cp <= 0x2069);
}

char *sph_quote(char *buf, size_t cap, const char *text, size_t len)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t pos = 0, i = 0, chars = 0;
    /* room kept for "..." and the NUL */
    const size_t room = cap > 4 ? cap - 4 : 0;
    while (i < len) {
        if (chars == SPH_QUOTE_MAX)
            break;
        size_t k;
        long cp = utf8_next(s + i, len - i, &k);
        char esc[24]; /* room for any long, as the compiler checks */
        const char *piece = (const char *)s + i;
        size_t plen = k;
        if (cp < 0 || needs_escape(cp)) {
            if (cp == '\t' || cp == '\n' || cp == '\r')
                snprintf(esc, sizeof esc, "\\%c", cp == '\t' ? 't' : cp == '\n' ? 'n' : 'r');
            else if (cp < 0x80) /* a control byte, or one byte of invalid UTF-8 */
                snprintf(esc, sizeof esc, "\\x%02x", cp < 0 ? s[i] : (unsigned)cp);
            else
                snprintf(esc, sizeof esc, "\\u%04lx", (unsigned long)cp);
            piece = esc;
            plen = strlen(esc);
        }
        if (pos + plen > room)
            break;
        memcpy(buf + pos, piece, plen);
        pos += plen;
        i += k;
        chars++;
    }
    if (i < len && cap >= 4) {
        memcpy(buf + pos, "...", 3);
        pos += 3;
    }
    if (cap)
        buf[pos < cap ? pos : cap - 1] = '\0';
    return buf;
}

char *sph_quote_str(char *buf, size_t cap, const char *text)
{
    return sph_quote(buf, cap, text, strlen(text));
}

int sph_quote_is_clean(const char *text)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t n = strlen(text), i = 0;
    while (i < n) {
        size_t k;
        long cp = utf8_next(s + i, n - i, &k);
        if (cp < 0 || needs_escape(cp))
            return 0;
        i += k;
    }
    return 1;
}
