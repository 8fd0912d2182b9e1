#include "io_ini_pos_vel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ld_reader.h"
#include "sph_array.h"

void io_ini_pos_vel_free(struct sph_ini_pos_vel *e)
{
    free(e->x);
    free(e->z);
    free(e->u);
    free(e->w);
    memset(e, 0, sizeof *e);
}

enum sph_status io_ini_pos_vel_read(const char *text, size_t len, const char *name,
                                    struct sph_ini_pos_vel *e, struct sph_err *err)
{
    struct ld_reader r;
    enum sph_status st;
    memset(e, 0, sizeof *e);
    ld_init(&r, name, text, len);
    ld_begin(&r);
    if ((st = ld_int(&r, "np", &e->np, err)) || (st = ld_int(&r, "nb", &e->nb, err)) ||
        (st = ld_int(&r, "nbf", &e->nbf, err)))
        return st;
    const int counts_line = r.read_line;
    ld_end(&r);
    if (e->np < 1 || e->nb < 0 || e->nbf < 0 || e->nb > e->np || e->nbf > e->nb)
        return sph_fail(err, SPH_EINPUT,
                        "%s:%d: np, nb, nbf: expected 0 <= nbf <= nb <= np and np >= 1, got '%d, %d, %d'",
                        name, counts_line, e->np, e->nb, e->nbf);
    ld_begin(&r);
    if ((st = ld_f64(&r, "dx", &e->dx, err)) || (st = ld_f64(&r, "dz", &e->dz, err)))
        return st;
    const int spacing_line = r.read_line;
    ld_end(&r);
    if (!(e->dx > 0 && e->dz > 0 && isfinite(e->dx) && isfinite(e->dz)))
        return sph_fail(err, SPH_EINPUT, "%s:%d: dx, dz: expected positive spacings, got '%.9g, %.9g'",
                        name, spacing_line, e->dx, e->dz);
    if ((st = ld_line_int(&r, "lattice", &e->lattice, err)))
        return st;
    size_t cap = 0;
    for (int n = 0; n < e->np; n++) {
        if (ld_at_eof(&r)) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: np: expected %d particle records (x, z, u, w), found %d",
                          name, counts_line, e->np, n);
            goto fail;
        }
        if ((size_t)n == cap) {
            cap = cap ? 2 * cap : 1024;
            if (SPH_RESIZE(e->x, cap) || SPH_RESIZE(e->z, cap) || SPH_RESIZE(e->u, cap) ||
                SPH_RESIZE(e->w, cap)) {
                st = sph_fail(err, SPH_EFAIL, "%s: out of memory", name);
                goto fail;
            }
        }
        e->x[n] = e->z[n] = 0;
        e->u[n] = e->w[n] = 0;
        ld_begin(&r);
        if ((st = ld_f64(&r, "particle x", &e->x[n], err)) ||
            (st = ld_f64(&r, "particle z", &e->z[n], err)) ||
            (st = ld_f32(&r, "particle u", &e->u[n], err)) ||
            (st = ld_f32(&r, "particle w", &e->w[n], err)))
            goto fail;
        const int line = r.read_line;
        ld_end(&r);
        if (!(isfinite(e->x[n]) && isfinite(e->z[n]) && isfinite(e->u[n]) && isfinite(e->w[n]))) {
            st = sph_fail(err, SPH_EINPUT, "%s:%d: particle %d: expected finite x, z, u, w", name,
                          line, n + 1);
            goto fail;
        }
    }
    return SPH_OK;
fail:
    io_ini_pos_vel_free(e);
    return st;
}
