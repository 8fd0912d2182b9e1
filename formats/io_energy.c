#include "io_energy.h"

#include <stdlib.h>
#include <string.h>

#define F(key, desc, unit, member)                                                                \
    { key, desc, unit, IO_F32, IO_E16_8, offsetof(struct sph_energy_row, member) }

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
    for (int i = 0; i < IO_ENERGY_NFIELDS; i++)
        io_put_value(sb, &io_energy_fields[i], row);
    sb_putc(sb, '\n');
}

enum sph_status io_energy_read(const char *text, size_t len, const char *name,
                               struct sph_energy_row **rows, size_t *n, struct sph_err *err)
{
    struct ld_reader r;
    ld_init(&r, name, text, len);
    *rows = NULL;
    *n = 0;
    size_t cap = 0;
    while (!ld_at_eof(&r)) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 64;
            struct sph_energy_row *p = realloc(*rows, cap * sizeof **rows);
            if (!p) {
                free(*rows);
                *rows = NULL;
                return sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
            }
            *rows = p;
        }
        struct sph_energy_row *row = &(*rows)[*n];
        memset(row, 0, sizeof *row);
        ld_begin(&r);
        for (int i = 0; i < IO_ENERGY_NFIELDS; i++) {
            enum sph_status st = io_get_value(&r, &io_energy_fields[i], row, err);
            if (st) {
                free(*rows);
                *rows = NULL;
                *n = 0;
                return st;
            }
        }
        ld_end(&r);
        (*n)++;
    }
    return SPH_OK;
}
