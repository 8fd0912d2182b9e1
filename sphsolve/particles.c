#include "particles.h"

#include <stdlib.h>
#include <string.h>

#define POS_FIELDS(X) X(x) X(z) X(xo) X(zo)
#define REAL_FIELDS(X)                                                                            \
    X(u) X(w) X(uo) X(wo) X(rho) X(rhoo) X(p) X(cs) X(m) X(pvol) X(pr) X(te) X(teo) X(ax) X(az)   \
    X(ar) X(ate) X(ux) X(wx) X(udot) X(wdot) X(rdot) X(tedot) X(xdot) X(zdot) X(xcor) X(zcor)     \
    X(sum_wab) X(rho_sum) X(beta0) X(beta1x) X(beta1z)

enum sph_status particles_alloc(struct sph_particles *p, size_t n, struct sph_err *err)
{
    memset(p, 0, sizeof *p);
    size_t k = n ? n : 1;
    int bad = 0;
#define ALLOC(f)                                                                                  \
    p->f = calloc(k, sizeof *p->f);                                                               \
    bad |= p->f == NULL;
    POS_FIELDS(ALLOC)
    REAL_FIELDS(ALLOC)
#undef ALLOC
    p->flag = calloc(k, sizeof *p->flag);
    p->mls = calloc(6 * k, sizeof *p->mls);
    p->n = n;
    if (bad || !p->flag || !p->mls) {
        particles_free(p);
        return sph_fail(err, SPH_EFAIL, "out of memory for %zu particles", n);
    }
    return SPH_OK;
}

void particles_free(struct sph_particles *p)
{
#define FREE(f) free(p->f);
    POS_FIELDS(FREE)
    REAL_FIELDS(FREE)
#undef FREE
    free(p->flag);
    free(p->mls);
    memset(p, 0, sizeof *p);
}
