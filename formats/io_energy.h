/* ENERGY: one (7e16.8) line per record: time, kinetic, potential and
 * thermal energy of the fluid, then the same three for the boundaries. */
#ifndef SPH_IO_ENERGY_H
#define SPH_IO_ENERGY_H

#include "fields.h"

struct sph_energy_row {
    double time;
    double ek_fluid, ep_fluid, te_fluid;
    double ek_bound, ep_bound, te_bound;
};

#define IO_ENERGY_NFIELDS 7
extern const struct io_field io_energy_fields[IO_ENERGY_NFIELDS];

void io_energy_row(struct strbuf *sb, const struct sph_energy_row *row);
enum sph_status io_energy_read(const char *text, size_t len, const char *name,
                               struct sph_energy_row **rows, size_t *n, struct sph_err *err);

#endif
