/* sph_quote (formats/sph_quote.h): what input quoted in messages becomes. */
#include "../check.h"
#include "sph_quote.h"

static char buf[SPH_QUOTE_CAP];

static const char *q(const char *text, size_t len) { return sph_quote(buf, sizeof buf, text, len); }

int main(void)
{
    /* printable ASCII and a backslash stay as they are */
    CHECK_STR(q("3.0e-2 x\\y", 10), "3.0e-2 x\\y");
    /* control bytes, DEL, NUL */
    CHECK_STR(q("a\tb\rc\nd", 7), "a\\tb\\rc\\nd");
    CHECK_STR(q("\x01\x1b[0m\x7f", 6), "\\x01\\x1b[0m\\x7f");
    CHECK_STR(q("a\0b", 3), "a\\x00b");
    /* valid UTF-8 is kept: 2, 3 and 4 bytes */
    CHECK_STR(q("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8a", 14),
              "\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8c\x8a");
    /* invalid UTF-8, byte by byte: a lone continuation, a lead without its
     * continuation, an overlong form, a surrogate, above U+10FFFF, a cut
     * sequence at the end */
    CHECK_STR(q("\x80", 1), "\\x80");
    CHECK_STR(q("\xc3(", 2), "\\xc3(");
    CHECK_STR(q("\xc0\xaf", 2), "\\xc0\\xaf");
    CHECK_STR(q("\xe0\x80\xaf", 3), "\\xe0\\x80\\xaf");
    CHECK_STR(q("\xed\xa0\x80", 3), "\\xed\\xa0\\x80");
    CHECK_STR(q("\xf4\x90\x80\x80", 4), "\\xf4\\x90\\x80\\x80");
    CHECK_STR(q("ok\xe2\x82", 4), "ok\\xe2\\x82");
    /* C1 controls and the bidirectional controls, as code points */
    CHECK_STR(q("\xc2\x85\xc2\x9b", 4), "\\u0085\\u009b");
    CHECK_STR(q("a\xe2\x80\xae" "b\xe2\x81\xa6", 8), "a\\u202eb\\u2066");
    CHECK_STR(q("\xe2\x80\xa8", 3), "\\u2028");
    /* at most SPH_QUOTE_MAX characters, then "..." */
    char long_text[100];
    memset(long_text, 'x', sizeof long_text);
    char want[SPH_QUOTE_MAX + 4];
    memset(want, 'x', SPH_QUOTE_MAX);
    strcpy(want + SPH_QUOTE_MAX, "...");
    CHECK_STR(q(long_text, sizeof long_text), want);
    want[SPH_QUOTE_MAX] = '\0'; /* exactly the limit: no "..." */
    CHECK_STR(q(long_text, SPH_QUOTE_MAX), want);
    /* characters are counted, not bytes: 40 two-byte characters fit */
    char accents[2 * (SPH_QUOTE_MAX + 1) + 1];
    for (int i = 0; i <= SPH_QUOTE_MAX; i++)
        memcpy(accents + 2 * i, "\xc3\xa9", 2);
    q(accents, 2 * (SPH_QUOTE_MAX + 1));
    CHECK_INT(strlen(buf), 2 * SPH_QUOTE_MAX + 3);
    CHECK(!strcmp(buf + 2 * SPH_QUOTE_MAX, "..."));
    /* the worst case fits SPH_QUOTE_CAP: 40 bidirectional controls */
    char bidi[3 * SPH_QUOTE_MAX + 3];
    for (int i = 0; i <= SPH_QUOTE_MAX; i++)
        memcpy(bidi + 3 * i, "\xe2\x80\xae", 3);
    q(bidi, sizeof bidi);
    CHECK_INT(strlen(buf), 6 * SPH_QUOTE_MAX + 3);
    /* a small buffer cuts at a whole character or escape, with "..." */
    char small[10];
    CHECK_STR(sph_quote(small, sizeof small, "\x01\x02\x03", 3), "\\x01...");
    CHECK_STR(sph_quote(small, sizeof small, "abcdefghij", 10), "abcdef...");
    CHECK_STR(sph_quote(small, 4, "abcdefghij", 10), "...");
    /* the result is always clean; raw text is not */
    CHECK(sph_quote_is_clean(q("\x01\xff\xc2\x85\xe2\x80\xae", 7)));
    CHECK(sph_quote_is_clean("caf\xc3\xa9 \\x01"));
    CHECK(!sph_quote_is_clean("a\tb"));
    CHECK(!sph_quote_is_clean("\xff"));
    CHECK(!sph_quote_is_clean("\xc2\x9b"));
    CHECK(!sph_quote_is_clean("\xe2\x80\xae"));
    CHECK_STR(sph_quote_str(buf, sizeof buf, "NaN"), "NaN");
    return check_failures;
}
