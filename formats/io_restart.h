/* RESTART: one line (i8,e16.8,i8,e16.8): step, time, last PART number, dt. */
#ifndef SPH_IO_RESTART_H
#define SPH_IO_RESTART_H

#include "fields.h"

struct sph_restart {
    int itime;
    double time;
    int ngrab;
    double dt;
};

void io_restart_write(struct strbuf *sb, const struct sph_restart *r);
enum sph_status io_restart_read(const char *text, size_t len, const char *name,
                                struct sph_restart *r, struct sph_err *err);

#endif
