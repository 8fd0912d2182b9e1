#include "particles.h"

#include "diffusion/density_diffusion.h"
#include "parallel.h"

#include <stdlib.h>
#include <string.h>

#define POS_FIELDS(X) X(x) X(z) X(xo) X(zo) SPH_3D(X(y) X(yo))
#define REAL_FIELDS(X)                                                                            \
    X(u) X(w) X(uo) X(wo) X(rho) X(rhoo) X(p) X(cs) X(m) X(pvol) X(pr) X(te) X(teo) X(ax) X(az)   \
    X(ar) X(ate) X(ux) X(wx) SPH_3D(X(v) X(vo) X(ay) X(vx))
/* allocated only where the options need them (particles_alloc_options) */
#define SPS_FIELDS(X) X(dudx) X(dudz) X(dwdx) X(dwdz) X(txx) X(txz) X(tzz)
#define VERLET_FIELDS(X) X(u_prev) X(w_prev) X(rho_prev) X(te_prev) SPH_3D(X(v_prev))
#define BEEMAN_FIELDS(X)                                                                          \
    X(du_o) X(dw_o) X(drho_o) X(du_m1) X(dw_m1) X(drho_m1) SPH_3D(X(dv_o) X(dv_m1))
#define VORTICITY_FIELDS(X) X(curl_a) X(curl_b)
#define KC_FIELDS(X) X(kc_scale)
#define KGC_FIELDS(X)                                                                             \
    X(kgc_m11) X(kgc_m12) X(kgc_m21) X(kgc_m22) X(kgc_l11) X(kgc_l12) X(kgc_l21) X(kgc_l22)
#define DSPH_FIELDS(X)                                                                            \
    X(dsph_xx) X(dsph_xz) X(dsph_zz) X(dsph_gx) X(dsph_gz)                                        \
    SPH_3D(X(dsph_xy) X(dsph_yy) X(dsph_yz) X(dsph_gy))
#define DD_FIELDS(X) X(dd_inner)
#define SHIFT_FIELDS(X) X(shift_cx) X(shift_cz) X(shift_div) SPH_3D(X(shift_cy))
#define CONSERVATIVE_FIELDS(X)                                                                    \
    X(vrho) X(vrhou) X(vrhow) X(vte) X(etot) X(vol_o) X(vrho_o) X(vrhou_o) X(vrhow_o)             \
    X(vte_o)
#define RIEMANN_FIELDS(X)                                                                         \
    X(g_rho_x) X(g_rho_z) X(g_mu_x) X(g_mu_z) X(g_mw_x) X(g_mw_z) X(g_e_x) X(g_e_z) X(go_rho_x)   \
    X(go_rho_z) X(go_mu_x) X(go_mu_z) X(go_mw_x) X(go_mw_z) X(go_e_x) X(go_e_z) X(mu) X(mw)        \
    X(orho) X(avol)
#define OPTIONAL_FIELDS(X)                                                                        \
    SPS_FIELDS(X) VERLET_FIELDS(X) BEEMAN_FIELDS(X) VORTICITY_FIELDS(X) KC_FIELDS(X)             \
    KGC_FIELDS(X) DSPH_FIELDS(X) DD_FIELDS(X) SHIFT_FIELDS(X) CONSERVATIVE_FIELDS(X) RIEMANN_FIELDS(X)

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
    if (SPH_OPT(run, density_diffusion) == DENSITY_DIFFUSION_ANTUONO) {
        DSPH_FIELDS(ALLOC)
    }
    if (diffusion_beside_walls(run)) {
        DD_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, shifting) == SHIFTING_LIND) {
        SHIFT_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, riemann) == RIEMANN_CONSERVATIVE) {
        CONSERVATIVE_FIELDS(ALLOC)
    }
    if (SPH_OPT(run, riemann) != RIEMANN_NONE) {
        RIEMANN_FIELDS(ALLOC)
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

/* new values [a, b) of one array into dst, through the permutation
 * (the type chosen once per array, not per value) */
static void permute_gather(const struct permute_field *f, const int *order, size_t a, size_t b,
                           double *dst)
{
    switch (f->type) {
    case PERMUTE_POS:
        for (size_t s = a; s < b; s++)
            dst[s] = (double)((const sph_pos *)f->a)[order[s]];
        break;
    case PERMUTE_REAL:
        for (size_t s = a; s < b; s++)
            dst[s] = (double)((const sph_real *)f->a)[order[s]];
        break;
    default:
        for (size_t s = a; s < b; s++)
            dst[s] = (double)((const int *)f->a)[order[s]];
    }
}

/* and back into slots first + [a, b) */
static void permute_scatter(const struct permute_field *f, size_t first, size_t a, size_t b,
                            const double *src)
{
    switch (f->type) {
    case PERMUTE_POS:
        for (size_t s = a; s < b; s++)
            ((sph_pos *)f->a)[first + s] = (sph_pos)src[s];
        break;
    case PERMUTE_REAL:
        for (size_t s = a; s < b; s++)
            ((sph_real *)f->a)[first + s] = (sph_real)src[s];
        break;
    default:
        for (size_t s = a; s < b; s++)
            ((int *)f->a)[first + s] = (int)src[s];
    }
}

/* every array a permutation may move: the fields, flag, id and an extra */
#define PERMUTE_COUNT(x) +1
enum { PERMUTE_FIELDS = 3 POS_FIELDS(PERMUTE_COUNT) REAL_FIELDS(PERMUTE_COUNT)
                            OPTIONAL_FIELDS(PERMUTE_COUNT) };
#undef PERMUTE_COUNT

void particles_permute(struct sph_particles *p, size_t first, size_t last, const int *order,
                       int *extra, const struct sph_shares *shares)
{
    const size_t m = last - first;
    struct permute_field f[PERMUTE_FIELDS];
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
                permute_gather(&f[g + r], order, a, b, p->scratch + (size_t)r * m);
#pragma omp barrier
            for (int r = 0; r < ng; r++)
                permute_scatter(&f[g + r], first, a, b, p->scratch + (size_t)r * m);
#pragma omp barrier
        }
        for (size_t s = a; s < b; s++)
            p->slot[p->id[first + s]] = (int)(first + s);
    }
}
