/* RESUME.bin's container (formats/io_resume.h): what is written reads back
 * bit for bit, and every kind of damage is refused with a message naming
 * the file: truncation at any byte, any flipped bit, a missing section, a
 * wrong type or count, trailing bytes. And the CRC-32: its check value,
 * and agreement with a bit-by-bit CRC for every length and alignment. */
#include <stdint.h>
#include <unistd.h>

#include "check.h"
#include "fileio.h"
#include "io_resume.h"

static char *write_sample(const char *path, size_t *len)
{
    struct io_resume_writer w;
    struct sph_err err;
    const double d[3] = {1.0 / 3.0, -0.0, 1e300};
    const float f[2] = {0.1f, 3.0f};
    const int32_t i[4] = {1, -2, 3, 2147483647};
    const long long l[1] = {-9000000000LL};
    CHECK(io_resume_begin(&w, path, &err) == SPH_OK);
    CHECK(io_resume_put(&w, "reals", IO_RESUME_F64, 3, d, &err) == SPH_OK);
    CHECK(io_resume_put(&w, "floats", IO_RESUME_F32, 2, f, &err) == SPH_OK);
    CHECK(io_resume_put(&w, "ints", IO_RESUME_I32, 4, i, &err) == SPH_OK);
    CHECK(io_resume_put(&w, "longs", IO_RESUME_I64, 1, l, &err) == SPH_OK);
    CHECK(io_resume_put(&w, "text", IO_RESUME_BYTES, 5, "INDAT", &err) == SPH_OK);
    CHECK(io_resume_put(&w, "empty", IO_RESUME_F64, 0, NULL, &err) == SPH_OK);
    CHECK(io_resume_commit(&w, &err) == SPH_OK);
    char *text;
    CHECK(sph_read_file(path, &text, len, &err) == SPH_OK);
    return text;
}

/* CRC-32, bit by bit, as the definition reads */
static uint32_t crc32_bitwise(uint32_t crc, const unsigned char *p, size_t n)
{
    crc = ~crc;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

static void check_crc(void)
{
    /* the standard check value of CRC-32 */
    CHECK(io_resume_crc32(0, "123456789", 9) == 0xCBF43926u);
    unsigned char buf[300];
    uint32_t x = 12345;
    for (size_t i = 0; i < sizeof buf; i++) {
        x = x * 1103515245u + 12345u;
        buf[i] = (unsigned char)(x >> 16);
    }
    int bad = 0;
    for (size_t off = 0; off < 9; off++)
        for (size_t n = 0; off + n <= sizeof buf; n++)
            bad += io_resume_crc32(7, buf + off, n) != crc32_bitwise(7, buf + off, n);
    CHECK(bad == 0);
    /* in pieces, as the writer feeds it */
    CHECK(io_resume_crc32(io_resume_crc32(0, buf, 13), buf + 13, 200) ==
          crc32_bitwise(0, buf, 213));
}

int main(void)
{
    check_crc();
    char path[] = "/tmp/test_io_resume_XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    close(fd);
    size_t len;
    char *text = write_sample(path, &len);
    struct io_resume r;
    struct sph_err err;
    CHECK(io_resume_parse(text, len, "R", &r, &err) == SPH_OK);
    CHECK_INT(r.n, 6);
    double d[3];
    float f[2];
    int32_t i[4];
    long long l[1];
    char t[5];
    CHECK(io_resume_get(&r, "reals", IO_RESUME_F64, 3, d, &err) == SPH_OK);
    CHECK(d[0] == 1.0 / 3.0 && d[2] == 1e300 && signbit(d[1]));
    CHECK(io_resume_get(&r, "floats", IO_RESUME_F32, 2, f, &err) == SPH_OK);
    CHECK(f[0] == 0.1f && f[1] == 3.0f);
    CHECK(io_resume_get(&r, "ints", IO_RESUME_I32, 4, i, &err) == SPH_OK);
    CHECK(i[1] == -2 && i[3] == 2147483647);
    CHECK(io_resume_get(&r, "longs", IO_RESUME_I64, 1, l, &err) == SPH_OK);
    CHECK(l[0] == -9000000000LL);
    CHECK(io_resume_get(&r, "text", IO_RESUME_BYTES, 5, t, &err) == SPH_OK);
    CHECK(!memcmp(t, "INDAT", 5));
    CHECK(io_resume_get(&r, "empty", IO_RESUME_F64, 0, NULL, &err) == SPH_OK);
    /* the reader's questions that have other answers */
    CHECK(io_resume_get(&r, "reals", IO_RESUME_F32, 3, d, &err) == SPH_EINPUT);
    CHECK(strstr(err.msg, "R: section 'reals': expected 3 values of type 3, got 3 of type 4"));
    CHECK(io_resume_get(&r, "reals", IO_RESUME_F64, 4, d, &err) == SPH_EINPUT);
    CHECK(io_resume_get(&r, "none", IO_RESUME_F64, 1, d, &err) == SPH_EINPUT);
    CHECK(strstr(err.msg, "R: section 'none' is missing"));
    io_resume_free(&r);

    /* cut at every byte: refused, naming the file */
    int cut_refused = 0;
    for (size_t k = 0; k < len; k++) {
        struct io_resume q;
        if (io_resume_parse(text, k, "R", &q, &err) == SPH_EINPUT && !strncmp(err.msg, "R: ", 3))
            cut_refused++;
        io_resume_free(&q);
    }
    CHECK_INT(cut_refused, len);
    /* every bit flipped, one at a time: refused (the checksums) */
    int flip_refused = 0;
    for (size_t k = 0; k < len; k++)
        for (int b = 0; b < 8; b++) {
            text[k] ^= (char)(1 << b);
            struct io_resume q;
            if (io_resume_parse(text, len, "R", &q, &err) == SPH_EINPUT)
                flip_refused++;
            io_resume_free(&q);
            text[k] ^= (char)(1 << b);
        }
    CHECK_INT(flip_refused, 8 * len);
    /* a byte after the end section */
    char *longer = malloc(len + 1);
    memcpy(longer, text, len);
    longer[len] = 0;
    CHECK(io_resume_parse(longer, len + 1, "R", &r, &err) == SPH_EINPUT);
    CHECK(strstr(err.msg, "1 bytes after the end section"));
    io_resume_free(&r);
    free(longer);
    free(text);
    unlink(path);
    return check_summary("test_io_resume");
}
