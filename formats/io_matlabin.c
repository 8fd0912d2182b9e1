#include "io_matlabin.h"

#define F(key, desc, unit, type, fmt, member)                                                     \
    { key, desc, unit, type, fmt, offsetof(struct sph_matlabin, member) }

const struct io_field io_matlabin_fields[IO_MATLABIN_NFIELDS] = {
    F("np", "number of particles", "", IO_INT, IO_LI, np),
    F("vlx", "domain length x", "m", IO_F32, IO_LR4, vlx),
    F("vly", "domain length y", "m", IO_F32, IO_LR4, vly),
    F("vlz", "domain height z", "m", IO_F32, IO_LR4, vlz),
    F("out", "output interval", "s", IO_F32, IO_LR4, out),
    F("nb", "number of boundary particles", "", IO_INT, IO_LI, nb),
    F("nbf", "number of fixed boundary particles", "", IO_INT, IO_LI, nbf),
};

void io_matlabin_write(struct strbuf *sb, const struct sph_matlabin *m)
{
    io_put_lines(sb, io_matlabin_fields, IO_MATLABIN_NFIELDS, m);
}

enum sph_status io_matlabin_read(const char *text, size_t len, const char *name,
                              struct sph_matlabin *m, struct sph_err *err)
{
    return io_read_line_file(text, len, name, io_matlabin_fields, IO_MATLABIN_NFIELDS, m, sizeof *m, NULL,
                             err);
}
