#include "particles.h"

#include <stdlib.h>
#include <string.h>

#define POS_FIELDS(X) X(x) X(z) X(xo) X(zo)
#define REAL_FIELDS(X)                                                                            \
    X(u) X(w) X(uo) X(wo) X(rho) X(rhoo) X(p) X(cs) X(m) X(pvol) X(pr) X(te) X(teo) X(ax) X(az)   \
    X(ar) X(ate) X(ux) X(wx)
/* allocated only where the options need them (particles_alloc_options) */
#define SPS_FIELDS(X) X(dudx) X(dudz) X(dwdx) X(dwdz) X(txx) X(txz) X(tzz)
#define VERLET_FIELDS(X) X(u_prev) X(w_prev) X(rho_prev) X(te_prev)
#define BEEMAN_FIELDS(X) X(du_o) X(dw_o) X(drho_o) X(du_m1) X(dw_m1) X(drho_m1)
#define VORTICITY_FIELDS(X) X(curl_a) X(curl_b)
#define KC_FIELDS(X) X(kc_scale)
#define KGC_FIELDS(X)                                                                             \
    X(kgc_m11) X(kgc_m12) X(kgc_m21) X(kgc_m22) X(kgc_l11) X(kgc_l12) X(kgc_l21) X(kgc_l22)
#define OPTIONAL_FIELDS(X)                                                                        \
    SPS_FIELDS(X) VERLET_FIELDS(X) BEEMAN_FIELDS(X) VORTICITY_FIELDS(X) KC_FIELDS(X)             \
    KGC_FIELDS(X)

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
    p->id = calloc(k, sizeof *p->id);
    p->slot = calloc(k, sizeof *p->slot);
    p->scratch = calloc(k, sizeof *p->scratch);
    p->n = n;
    bad |= !p->id || !p->slot || !p->scratch;
    for (size_t i = 0; !bad && i < n; i++)
        p->id[i] = p->slot[i] = (int)i;
    if (bad || !p->flag) {
        particles_free(p);
        return sph_fail(err, SPH_EFAIL, "out of memory for %zu particles", n);
    }
    return SPH_OK;
}

enum sph_status particles_alloc_options(struct sph_run *run, struct sph_err *err)
{
    struct sph_particles *p = &run->p;
    size_t k = p->n ? p->n : 1;
    int bad = 0;
#define ALLOC(f)                                                                                  \
    if (!p->f)                                                                                    \
        p->f = calloc(k, sizeof *p->f);                                                           \
    bad |= p->f == NULL;
    if (SPH_OPT(run, viscosity) == VISCOSITY_LAMINAR_SPS) {
        SPS_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, integrator) == INTEGRATOR_VERLET) {
        VERLET_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, integrator) == INTEGRATOR_BEEMAN) {
        BEEMAN_FIELDS(ALLOC)
    }
    if (run->par.vorticity == 1) {
        VORTICITY_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, kernel_correction) == KERNEL_CORRECTION_KC) {
        KC_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, kernel_correction) == KERNEL_CORRECTION_KGC) {
        KGC_FIELDS(ALLOC)
    }
#undef ALLOC
    if (bad)
        return sph_fail(err, SPH_EFAIL, "out of memory for the option fields of %zu particles",
                        p->n);
    return SPH_OK;
}

void particles_free(struct sph_particles *p)
{
#define FREE(f) free(p->f);
    POS_FIELDS(FREE)
    REAL_FIELDS(FREE)
    OPTIONAL_FIELDS(FREE)
#undef FREE
    free(p->flag);
    free(p->id);
    free(p->slot);
    free(p->scratch);
    memset(p, 0, sizeof *p);
}

/* gathers one array through the permutation, via the scratch buffer */
static void permute_real(sph_real *a, double *tmp, size_t first, size_t m, const int *order)
{
    for (size_t s = 0; s < m; s++)
        tmp[s] = (double)a[order[s]];
    for (size_t s = 0; s < m; s++)
        a[first + s] = (sph_real)tmp[s];
}

static void permute_pos(sph_pos *a, double *tmp, size_t first, size_t m, const int *order)
{
    for (size_t s = 0; s < m; s++)
        tmp[s] = (double)a[order[s]];
    for (size_t s = 0; s < m; s++)
        a[first + s] = (sph_pos)tmp[s];
}

static void permute_int(int *a, double *tmp, size_t first, size_t m, const int *order)
{
    for (size_t s = 0; s < m; s++)
        tmp[s] = (double)a[order[s]];
    for (size_t s = 0; s < m; s++)
        a[first + s] = (int)tmp[s];
}

void particles_permute(struct sph_particles *p, size_t first, size_t last, const int *order)
{
    const size_t m = last - first;
    /* the scratch holds m values; order[] names absolute old slots */
#define PERM_POS(f) permute_pos(p->f, p->scratch, first, m, order);
#define PERM_REAL(f) permute_real(p->f, p->scratch, first, m, order);
    POS_FIELDS(PERM_POS)
    REAL_FIELDS(PERM_REAL)
#define PERM_OPTIONAL(f)                                                                          \
    if (p->f)                                                                                     \
        permute_real(p->f, p->scratch, first, m, order);
    OPTIONAL_FIELDS(PERM_OPTIONAL)
#undef PERM_OPTIONAL
#undef PERM_POS
#undef PERM_REAL
    permute_int(p->flag, p->scratch, first, m, order);
    permute_int(p->id, p->scratch, first, m, order);
    for (size_t s = first; s < last; s++)
        p->slot[p->id[s]] = (int)s;
}
