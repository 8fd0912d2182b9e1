#include "particles.h"

#include "parallel.h"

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
    p->scratch = calloc(k * PARTICLES_PERMUTE_ROWS, sizeof *p->scratch);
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

/* The arrays of a permutation: their address and element type */
enum { PERMUTE_POS, PERMUTE_REAL, PERMUTE_INT };
struct permute_field {
    void *a;
    int type;
};

static double permute_load(const struct permute_field *f, size_t i)
{
    switch (f->type) {
    case PERMUTE_POS:
        return (double)((const sph_pos *)f->a)[i];
    case PERMUTE_REAL:
        return (double)((const sph_real *)f->a)[i];
    default:
        return (double)((const int *)f->a)[i];
    }
}

static void permute_store(const struct permute_field *f, size_t i, double v)
{
    switch (f->type) {
    case PERMUTE_POS:
        ((sph_pos *)f->a)[i] = (sph_pos)v;
        break;
    case PERMUTE_REAL:
        ((sph_real *)f->a)[i] = (sph_real)v;
        break;
    default:
        ((int *)f->a)[i] = (int)v;
    }
}

void particles_permute(struct sph_particles *p, size_t first, size_t last, const int *order,
                       int *extra, const struct sph_shares *shares)
{
    const size_t m = last - first;
    struct permute_field f[64];
    int nf = 0;
#define PERM_POS(x) f[nf++] = (struct permute_field){p->x, PERMUTE_POS};
#define PERM_REAL(x) f[nf++] = (struct permute_field){p->x, PERMUTE_REAL};
#define PERM_OPTIONAL(x)                                                                          \
    if (p->x)                                                                                     \
        f[nf++] = (struct permute_field){p->x, PERMUTE_REAL};
    POS_FIELDS(PERM_POS)
    REAL_FIELDS(PERM_REAL)
    OPTIONAL_FIELDS(PERM_OPTIONAL)
#undef PERM_OPTIONAL
#undef PERM_POS
#undef PERM_REAL
    f[nf++] = (struct permute_field){p->flag, PERMUTE_INT};
    f[nf++] = (struct permute_field){p->id, PERMUTE_INT};
    if (extra)
        f[nf++] = (struct permute_field){extra, PERMUTE_INT};
    /* Each thread gathers the new values of its share of the
     * slots (mostly its own particles: the order moves few far), a few
     * arrays at a time through the scratch rows, and once every thread
     * has read the old values, writes them back; so the particles stay
     * in their thread's cache, and a long list is not one thread's work. */
#pragma omp parallel if (m > 2048)
    {
        size_t a, b;
        sph_share(shares, 0, m, &a, &b);
        for (int g = 0; g < nf; g += PARTICLES_PERMUTE_ROWS) {
            const int ng = nf - g < PARTICLES_PERMUTE_ROWS ? nf - g : PARTICLES_PERMUTE_ROWS;
            for (int r = 0; r < ng; r++)
                for (size_t s = a; s < b; s++)
                    p->scratch[(size_t)r * m + s] = permute_load(&f[g + r], (size_t)order[s]);
#pragma omp barrier
            for (int r = 0; r < ng; r++)
                for (size_t s = a; s < b; s++)
                    permute_store(&f[g + r], first + s, p->scratch[(size_t)r * m + s]);
#pragma omp barrier
        }
        for (size_t s = a; s < b; s++)
            p->slot[p->id[first + s]] = (int)(first + s);
    }
}
