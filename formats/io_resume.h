/* RESUME.bin: the solver's full-precision state, from which `sphsolve
 * --resume` continues an interrupted run exactly. A small binary container
 * of named, typed, checksummed sections (the solver decides which,
 * sphsolve/resume.c); native little-endian numbers, since the snapshot is
 * read back by the same build on the same kind of machine.
 *
 *   "sphresum" (8 bytes), u32 version (1), u32 0
 *   per section: char name[32] (NUL-padded, printable), u32 type, u32 0,
 *                u64 count, count values (padded with zeros to 8 bytes),
 *                u32 CRC-32 of the header and the padded values, u32 0
 *   last: a section "end" of type IO_RESUME_END whose count is the number
 *         of sections before it; nothing may follow it.
 *
 * Written under a temporary name, flushed to the disk (fsync) and renamed,
 * so a RESUME.bin is complete or absent, also after a power loss. */
#ifndef SPH_IO_RESUME_H
#define SPH_IO_RESUME_H

#include <stddef.h>
#include <stdint.h>

#include "fileio.h"
#include "sph_error.h"

enum io_resume_type {
    IO_RESUME_END = 0,
    IO_RESUME_I32 = 1,
    IO_RESUME_I64 = 2,
    IO_RESUME_F32 = 3,
    IO_RESUME_F64 = 4,
    IO_RESUME_BYTES = 5,
};
#define IO_RESUME_NAME_MAX 32

struct io_resume_section {
    char name[IO_RESUME_NAME_MAX];
    int type;
    uint64_t count;
    const unsigned char *data; /* into the parsed buffer; not aligned */
};

struct io_resume {
    const char *path; /* for messages */
    struct io_resume_section *s;
    size_t n;
};

/* Parses a whole file held in data (which must outlive r). Any damage
 * (truncation, a bad checksum, an unknown type, a repeated name) is
 * SPH_EINPUT naming the file, the byte offset and the section. */
enum sph_status io_resume_parse(const char *data, size_t len, const char *path,
                                struct io_resume *r, struct sph_err *err);
/* Copies section `name`, which must have the given type and count, into
 * out (count values). */
enum sph_status io_resume_get(const struct io_resume *r, const char *name, int type,
                              uint64_t count, void *out, struct sph_err *err);
void io_resume_free(struct io_resume *r);

struct io_resume_writer {
    struct sph_stream out;
    uint32_t sections;
};
enum sph_status io_resume_begin(struct io_resume_writer *w, const char *path,
                                struct sph_err *err);
enum sph_status io_resume_put(struct io_resume_writer *w, const char *name, int type,
                              uint64_t count, const void *data, struct sph_err *err);
/* The end section, then the file reaches its name (durably). */
enum sph_status io_resume_commit(struct io_resume_writer *w, struct sph_err *err);
void io_resume_abort(struct io_resume_writer *w);

/* The sections' checksum, continued from crc (start with 0). */
uint32_t io_resume_crc32(uint32_t crc, const void *data, size_t n);

#endif
