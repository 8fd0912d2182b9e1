/* Input text quoted in messages ("got '...'"), made safe to print.
 *
 * A file that is not what it should be (a binary given as a Case file) must
 * not put control bytes on the user's terminal, nor invalid UTF-8 in a log.
 * sph_quote copies at most SPH_QUOTE_MAX characters of the text and writes
 * "..." after them when there are more. It keeps printable ASCII and valid
 * UTF-8 (names and comments in other languages stay readable) and escapes
 * the rest: \t \n \r, other control bytes and DEL as \xNN, every byte of an
 * invalid, overlong or surrogate UTF-8 sequence as \xNN, and the C1 controls
 * and the bidirectional-text controls (U+0080-U+009F, U+200E, U+200F,
 * U+202A-U+202E, U+2066-U+2069), which reorder or hide what a terminal
 * shows, as \uNNNN. A backslash is kept as it is: the result is for people
 * (a Windows path stays readable), not a reversible encoding. */
#ifndef SPH_QUOTE_H
#define SPH_QUOTE_H

#include <stddef.h>

/* characters of input quoted at most */
#define SPH_QUOTE_MAX 40
/* room that always holds them: 6 bytes per character escaped ("\u202e"),
 * "..." and the NUL */
#define SPH_QUOTE_CAP (6 * SPH_QUOTE_MAX + 4)

/* Writes the quoted form of text[0, len) into buf (cap bytes, at least 4;
 * SPH_QUOTE_CAP always holds SPH_QUOTE_MAX characters) and returns buf, so
 * that it can be a printf argument. The text may hold NUL bytes. */
char *sph_quote(char *buf, size_t cap, const char *text, size_t len);

/* The same for a NUL-terminated string. */
char *sph_quote_str(char *buf, size_t cap, const char *text);

/* 1 when s (NUL-terminated) is what sph_quote could have written:
 * valid UTF-8 without control characters. For tests and the fuzzers. */
int sph_quote_is_clean(const char *s);

#endif
