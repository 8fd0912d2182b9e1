#include "io_resume.h"

#include <stdlib.h>
#include <string.h>

static const char magic[8] = {'s', 'p', 'h', 'r', 'e', 's', 'u', 'm'};
enum { VERSION = 1, HEADER = 16, SECTION_HEADER = IO_RESUME_NAME_MAX + 16, TRAILER = 8 };

static size_t type_size(int type)
{
    switch (type) {
    case IO_RESUME_END: return 0;
    case IO_RESUME_I32: return 4;
    case IO_RESUME_I64: return 8;
    case IO_RESUME_F32: return 4;
    case IO_RESUME_F64: return 8;
    case IO_RESUME_BYTES: return 1;
    default: return (size_t)-1;
    }
}

/* CRC-32 (IEEE 802.3, reflected 0xEDB88320), eight bytes at a time by
 * the tables of slicing-by-8: a snapshot is written at every output, and
 * bit by bit its CRC took a few per cent of a small case's run.
 * crc_table[t][b] is the CRC of byte b followed by t zero bytes. */
static uint32_t crc_table[8][256];

static const uint32_t (*crc_tables(void))[256]
{
    /* built on first use; the snapshots are written and read by one thread */
    static int ready;
    if (!ready) {
        for (uint32_t b = 0; b < 256; b++) {
            uint32_t c = b;
            for (int k = 0; k < 8; k++)
                c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
            crc_table[0][b] = c;
        }
        for (int t = 1; t < 8; t++)
            for (int b = 0; b < 256; b++)
                crc_table[t][b] =
                    (crc_table[t - 1][b] >> 8) ^ crc_table[0][crc_table[t - 1][b] & 0xffu];
        ready = 1;
    }
    return (const uint32_t(*)[256])crc_table;
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

uint32_t io_resume_crc32(uint32_t crc, const void *data, size_t n)
{
    const uint32_t(*t)[256] = crc_tables();
    const unsigned char *p = data;
    crc = ~crc;
    for (; n >= 8; n -= 8, p += 8) {
        const uint32_t lo = crc ^ le32(p), hi = le32(p + 4);
        crc = t[7][lo & 0xffu] ^ t[6][(lo >> 8) & 0xffu] ^ t[5][(lo >> 16) & 0xffu] ^
              t[4][lo >> 24] ^ t[3][hi & 0xffu] ^ t[2][(hi >> 8) & 0xffu] ^
              t[1][(hi >> 16) & 0xffu] ^ t[0][hi >> 24];
    }
    for (; n > 0; n--, p++)
        crc = (crc >> 8) ^ t[0][(crc ^ *p) & 0xffu];
    return ~crc;
}

static uint32_t get_u32(const unsigned char *p)
{
    uint32_t v;
    memcpy(&v, p, sizeof v);
    return v;
}

static uint64_t get_u64(const unsigned char *p)
{
    uint64_t v;
    memcpy(&v, p, sizeof v);
    return v;
}

static size_t pad8(size_t n) { return (8 - n % 8) % 8; }

enum sph_status io_resume_parse(const char *text, size_t len, const char *path,
                                struct io_resume *r, struct sph_err *err)
{
    const unsigned char *data = (const unsigned char *)text;
    memset(r, 0, sizeof *r);
    r->path = path;
    if (len < HEADER || memcmp(data, magic, sizeof magic))
        return sph_fail(err, SPH_EINPUT, "%s: not a resume snapshot of sphsolve (no 'sphresum' "
                        "signature)", path);
    if (get_u32(data + 8) != VERSION || get_u32(data + 12) != 0)
        return sph_fail(err, SPH_EINPUT, "%s: resume snapshot version %u, expected %d", path,
                        get_u32(data + 8), VERSION);
    size_t off = HEADER, cap = 0;
    for (;;) {
        if (len - off < SECTION_HEADER) {
            io_resume_free(r);
            return sph_fail(err, SPH_EINPUT, "%s: byte %zu: expected a section header, got the "
                            "end of the file (the snapshot is truncated)", path, off);
        }
        const unsigned char *h = data + off;
        struct io_resume_section s;
        memset(&s, 0, sizeof s);
        memcpy(s.name, h, IO_RESUME_NAME_MAX);
        size_t nl = strnlen(s.name, IO_RESUME_NAME_MAX);
        int name_ok = nl > 0 && nl < IO_RESUME_NAME_MAX;
        for (size_t k = 0; k < IO_RESUME_NAME_MAX; k++)
            if (k < nl ? !(h[k] >= 0x21 && h[k] < 0x7f) : h[k] != 0)
                name_ok = 0;
        if (!name_ok) {
            io_resume_free(r);
            return sph_fail(err, SPH_EINPUT, "%s: byte %zu: expected a section name (1 to %d "
                            "printable characters), got other bytes", path, off,
                            IO_RESUME_NAME_MAX - 1);
        }
        uint32_t type = get_u32(h + IO_RESUME_NAME_MAX);
        s.type = (int)type;
        s.count = get_u64(h + IO_RESUME_NAME_MAX + 8);
        size_t es = type <= IO_RESUME_BYTES ? type_size((int)type) : (size_t)-1;
        if (es == (size_t)-1 || get_u32(h + IO_RESUME_NAME_MAX + 4) != 0) {
            io_resume_free(r);
            return sph_fail(err, SPH_EINPUT, "%s: section '%s': expected a type from 0 to %d, "
                            "got %u", path, s.name, IO_RESUME_BYTES, type);
        }
        size_t room = len - off - SECTION_HEADER;
        /* count * es + padding + trailer must fit what is left */
        if ((es && s.count > (room / es)) || s.count * es + pad8((size_t)(s.count * es)) + TRAILER >
                                                   room) {
            io_resume_free(r);
            return sph_fail(err, SPH_EINPUT, "%s: section '%s': %llu values do not fit the %zu "
                            "bytes left (the snapshot is truncated)", path, s.name,
                            (unsigned long long)s.count, room);
        }
        size_t body = (size_t)s.count * es, padded = body + pad8(body);
        s.data = h + SECTION_HEADER;
        uint32_t crc = io_resume_crc32(0, h, SECTION_HEADER + padded);
        if (crc != get_u32(h + SECTION_HEADER + padded) ||
            get_u32(h + SECTION_HEADER + padded + 4) != 0) {
            io_resume_free(r);
            return sph_fail(err, SPH_EINPUT, "%s: section '%s' at byte %zu: checksum mismatch "
                            "(the snapshot is damaged)", path, s.name, off);
        }
        off += SECTION_HEADER + padded + TRAILER;
        if (s.type == IO_RESUME_END) {
            if (strcmp(s.name, "end") || s.count != r->n) {
                io_resume_free(r);
                return sph_fail(err, SPH_EINPUT, "%s: the end section names %llu sections, %zu "
                                "were read", path, (unsigned long long)s.count, r->n);
            }
            if (off != len) {
                io_resume_free(r);
                return sph_fail(err, SPH_EINPUT, "%s: byte %zu: %zu bytes after the end section",
                                path, off, len - off);
            }
            return SPH_OK;
        }
        for (size_t k = 0; k < r->n; k++)
            if (!strcmp(r->s[k].name, s.name)) {
                io_resume_free(r);
                return sph_fail(err, SPH_EINPUT, "%s: section '%s' appears twice", path, s.name);
            }
        if (r->n == cap) {
            cap = cap ? 2 * cap : 32;
            struct io_resume_section *v = realloc(r->s, cap * sizeof *v);
            if (!v) {
                io_resume_free(r);
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", path);
            }
            r->s = v;
        }
        r->s[r->n++] = s;
    }
}

enum sph_status io_resume_get(const struct io_resume *r, const char *name, int type,
                              uint64_t count, void *out, struct sph_err *err)
{
    for (size_t k = 0; k < r->n; k++) {
        const struct io_resume_section *s = &r->s[k];
        if (strcmp(s->name, name))
            continue;
        if (s->type != type || s->count != count)
            return sph_fail(err, SPH_EINPUT, "%s: section '%s': expected %llu values of type %d, "
                            "got %llu of type %d", r->path, name, (unsigned long long)count,
                            type, (unsigned long long)s->count, s->type);
        if (count)
            memcpy(out, s->data, (size_t)count * type_size(type));
        return SPH_OK;
    }
    return sph_fail(err, SPH_EINPUT, "%s: section '%s' is missing", r->path, name);
}

void io_resume_free(struct io_resume *r)
{
    free(r->s);
    r->s = NULL;
    r->n = 0;
}

enum sph_status io_resume_begin(struct io_resume_writer *w, const char *path,
                                struct sph_err *err)
{
    w->sections = 0;
    SPH_TRY(sph_stream_open(&w->out, path, err));
    unsigned char h[HEADER] = {0};
    uint32_t v = VERSION;
    memcpy(h, magic, sizeof magic);
    memcpy(h + 8, &v, sizeof v);
    enum sph_status st = sph_stream_write(&w->out, (const char *)h, sizeof h, err);
    if (st)
        sph_stream_abort(&w->out);
    return st;
}

enum sph_status io_resume_put(struct io_resume_writer *w, const char *name, int type,
                              uint64_t count, const void *data, struct sph_err *err)
{
    unsigned char h[SECTION_HEADER] = {0};
    size_t nl = strlen(name), es = type_size(type);
    if (nl == 0 || nl >= IO_RESUME_NAME_MAX || es == (size_t)-1)
        return sph_fail(err, SPH_EFAIL, "%s: bad section '%s'", w->out.path, name);
    memcpy(h, name, nl);
    uint32_t t = (uint32_t)type;
    memcpy(h + IO_RESUME_NAME_MAX, &t, sizeof t);
    memcpy(h + IO_RESUME_NAME_MAX + 8, &count, sizeof count);
    const size_t body = (size_t)count * es;
    static const unsigned char zeros[8] = {0};
    uint32_t crc = io_resume_crc32(0, h, sizeof h);
    if (body)
        crc = io_resume_crc32(crc, data, body);
    crc = io_resume_crc32(crc, zeros, pad8(body));
    unsigned char tail[TRAILER] = {0};
    memcpy(tail, &crc, sizeof crc);
    enum sph_status st = sph_stream_write(&w->out, (const char *)h, sizeof h, err);
    if (!st && body)
        st = sph_stream_write(&w->out, data, body, err);
    if (!st)
        st = sph_stream_write(&w->out, (const char *)zeros, pad8(body), err);
    if (!st)
        st = sph_stream_write(&w->out, (const char *)tail, sizeof tail, err);
    if (!st && type != IO_RESUME_END)
        w->sections++;
    return st;
}

enum sph_status io_resume_commit(struct io_resume_writer *w, struct sph_err *err)
{
    enum sph_status st = io_resume_put(w, "end", IO_RESUME_END, w->sections, NULL, err);
    if (st) {
        sph_stream_abort(&w->out);
        return st;
    }
    return sph_stream_commit(&w->out, err);
}

void io_resume_abort(struct io_resume_writer *w) { sph_stream_abort(&w->out); }
