#include "io_energy.h"

#define F(key, desc, unit, member)                                                                \
    { key, desc, unit, IO_F64, IO_E16_8, offsetof(struct sph_energy_row, member) }

const struct io_field io_energy_fields[IO_ENERGY_NFIELDS] = {
    F("time", "simulated time", "s", time),
    F("Eki_p", "kinetic energy of the fluid", "J/m", ek_fluid),
    F("Epo_p", "potential energy of the fluid", "J/m", ep_fluid),
    F("TE_p", "thermal energy of the fluid", "J/m", te_fluid),
    F("Eki_b", "kinetic energy of the boundaries", "J/m", ek_bound),
    F("Epo_b", "potential energy of the boundaries", "J/m", ep_bound),
    F("TE_b", "thermal energy of the boundaries", "J/m", te_bound),
};

void io_energy_row(struct strbuf *sb, const struct sph_energy_row *row)
{
    io_put_row(sb, io_energy_fields, IO_ENERGY_NFIELDS, row);
}

enum sph_status io_energy_read(const char *text, size_t len, const char *name,
                               struct sph_energy_row **rows, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    ld_init(&r, name, text, len);
    void *v = NULL;
    enum sph_status st =
        io_get_rows(&r, io_energy_fields, IO_ENERGY_NFIELDS, sizeof **rows, &v, n, err);
    *rows = v;
    return st;
}
