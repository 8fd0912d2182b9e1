#include "mdbc.h"

#include <math.h>
#include <stdlib.h>

#include "../eos/eos.h"
#include "../kernel/kernel.h"
#include "../parallel.h"

#define MDBC_N (SPH_DIM + 1)

/* The axes of a position: x, [y,] z as indices into g[3] */
static const int mdbc_axes[SPH_DIM] = {0, SPH_3D(1, ) 2};

/* the fields interpolated at a ghost node: density, then the velocity */
#define MDBC_FIELDS (1 + SPH_DIM)

/* Solves a x = b (n = MDBC_N) by Gaussian elimination with partial
 * pivoting; 0 when the matrix is too near singular for the interpolation:
 * |det a| below 1e-3 (det a is dimensionless, about -1 in 2D and 1 in 3D
 * for a full kernel support, a few tenths with the ghost node at a free
 * surface; DualSPHysics takes the same bound), or a pivot below 1e-12 of
 * the largest entry. */
static int solve(sph_real a[MDBC_N][MDBC_N], sph_real b[MDBC_N], sph_real x[MDBC_N])
{
    sph_real amax = R(0.0);
    for (int i = 0; i < MDBC_N; i++)
        for (int j = 0; j < MDBC_N; j++)
            amax = r_max(amax, r_fabs(a[i][j]));
    if (!(amax > R(0.0)))
        return 0;
    sph_real det = R(1.0);
    for (int c = 0; c < MDBC_N; c++) {
        int piv = c;
        for (int i = c + 1; i < MDBC_N; i++)
            if (r_fabs(a[i][c]) > r_fabs(a[piv][c]))
                piv = i;
        if (!(r_fabs(a[piv][c]) > R(1e-12) * amax))
            return 0;
        det *= a[piv][c];
        if (piv != c) {
            for (int j = 0; j < MDBC_N; j++) {
                const sph_real t = a[c][j];
                a[c][j] = a[piv][j];
                a[piv][j] = t;
            }
            const sph_real t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (int i = c + 1; i < MDBC_N; i++) {
            const sph_real f = a[i][c] / a[c][c];
            for (int j = c; j < MDBC_N; j++)
                a[i][j] -= f * a[c][j];
            b[i] -= f * b[c];
        }
    }
    if (!(r_fabs(det) >= R(1e-3)))
        return 0;
    for (int i = MDBC_N - 1; i >= 0; i--) {
        sph_real s = b[i];
        for (int j = i + 1; j < MDBC_N; j++)
            s -= a[i][j] * x[j];
        x[i] = s / a[i][i];
    }
    return 1;
}

/* the cell coordinate of position v along an axis of the grid, unclamped */
static inline long cell_coord(sph_pos v, sph_real vmin, sph_real one_over_2h)
{
    return (long)floor((double)((sph_real)(v - vmin) * one_over_2h));
}

/* The interpolation at ghost node g of the density, first order:
 * x = [value at g, gradient], and of the nf - 1 velocity components after
 * it, zeroth order (Shepard, as English et al.: a first-order velocity
 * extrapolates wildly where the ghost node has few fluid neighbours, at
 * the free surface and the walls' tops): vel[q]. Returns 2 (first order),
 * 1 (Shepard density, zero gradient) or 0 (no fluid around g: x and vel
 * untouched). */
static int interpolate(const struct sph_run *run, const sph_pos g[3], int nf,
                       sph_real x[MDBC_N], sph_real vel[SPH_DIM])
{
    const struct sph_params *k = &run->par;
    const struct sph_particles *p = &run->p;
    const struct sph_cells *c = &run->cells;
    const int kernel = SPH_OPT(run, kernel);
    const sph_real *field[MDBC_FIELDS] = {p->rho, p->u, SPH_3D(p->v, ) p->w};
    /* moments row by row: [W, (r_j - g) W] then [dW/dx_a, (r_j - g) dW/dx_a] */
    sph_real a[MDBC_N][MDBC_N] = {{0}}, b[MDBC_FIELDS][MDBC_N] = {{0}};
    const long ix = cell_coord(g[0], c->xmin, k->one_over_2h);
    const long iz = cell_coord(g[2], c->zmin, k->one_over_2h);
#if SPH_DIM == 3
    const long iy = cell_coord(g[1], c->ymin, k->one_over_2h);
    const long ny = c->ncy;
#else
    const long iy = 0, ny = 1;
#endif
    const long nz = c->ncz;
    const int *start = c->start[KIND_FLUID], *list = c->list[KIND_FLUID];
    int found = 0;
    for (long cz = iz - 1; cz <= iz + 1; cz++)
        for (long cy = iy - (SPH_DIM == 3); cy <= iy + (SPH_DIM == 3); cy++)
            for (long cx = ix - 1; cx <= ix + 1; cx++) {
                if (cx < 0 || cx >= c->ncx || cy < 0 || cy >= ny || cz < 0 || cz >= nz)
                    continue;
                const long cell = cx + cy * c->ncx + cz * c->ncxy;
                if (cell >= c->nct)
                    continue;
                for (int e = start[cell]; e < start[cell + 1]; e++) {
                    const int j = list[e];
                    /* r_j - g */
                    const sph_pos d[3] = {p->x[j] - g[0], SPH_3D(p->y[j] - g[1]) SPH_2D(0), p->z[j] - g[2]};
                    const sph_real rr2 = (sph_real)(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    if (!(rr2 < k->fourh2))
                        continue;
                    sph_real w, f;
                    kernel_eval(k, kernel, rr2, &w, &f);
                    /* a fluid particle on the ghost node (a lattice puts
                     * one there): its gradient is zero, f r is 0/0 */
                    if (!(rr2 > R(1e-18)))
                        f = R(0.0);
                    const sph_real vj = p->m[j] / p->rho[j];
                    /* grad W with respect to g: f (g - r_j) */
                    sph_real row[MDBC_N];
                    row[0] = w;
                    for (int q = 0; q < SPH_DIM; q++)
                        row[q + 1] = -f * (sph_real)d[mdbc_axes[q]];
                    for (int i = 0; i < MDBC_N; i++) {
                        a[i][0] += vj * row[i];
                        for (int q = 0; q < SPH_DIM; q++)
                            a[i][q + 1] += vj * (sph_real)d[mdbc_axes[q]] * row[i];
                        for (int fi = 0; fi < nf; fi++)
                            b[fi][i] += vj * field[fi][j] * row[i];
                    }
                    found++;
                }
            }
    if (!found)
        return 0;
    const sph_real a00 = a[0][0];
    for (int q = 0; q + 1 < nf; q++)
        vel[q] = b[1 + q][0] / a00;
    const sph_real shepard = b[0][0] / a00;
    if (solve(a, b[0], x))
        return 2;
    x[0] = shepard;
    for (int q = 1; q < MDBC_N; q++)
        x[q] = R(0.0);
    return 1;
}

int mdbc_density_at(const struct sph_run *run, const sph_pos g[3], const sph_pos r[3],
                    sph_real *rho)
{
    sph_real x[MDBC_N], vel[SPH_DIM];
    const int how = interpolate(run, g, 1, x, vel);
    if (!how) {
        *rho = run->par.rho0;
        return 0;
    }
    sph_real v = x[0];
    for (int q = 0; q < SPH_DIM; q++)
        v += (sph_real)(r[mdbc_axes[q]] - g[mdbc_axes[q]]) * x[q + 1];
    *rho = v;
    return how;
}

int mdbc_state(const struct sph_run *run, size_t i, sph_real *rho, sph_real vb[SPH_DIM])
{
    const struct sph_particles *p = &run->p;
    const struct sph_mdbc *m = &run->mdbc;
    const sph_real rho0 = run->par.rho0;
    const int free_slip = SPH_OPT(run, mdbc) == MDBC_FREE_SLIP;
    const sph_pos g[3] = {m->gx[i], SPH_3D(m->gy[i]) SPH_2D(0), m->gz[i]};
    const sph_pos r[3] = {p->x[i], SPH_3D(p->y[i]) SPH_2D(0), p->z[i]};
    const sph_real vw[SPH_DIM] = {m->wall_u[i], SPH_3D(m->wall_v[i], ) m->wall_w[i]};
    sph_real x[MDBC_N];
    /* the ghost's velocity; with no fluid around it, the wall's */
    sph_real vg[SPH_DIM];
    for (int q = 0; q < SPH_DIM; q++)
        vg[q] = vw[q];
    const int how = interpolate(run, g, MDBC_FIELDS, x, vg);
    sph_real v = rho0;
    if (how) {
        v = x[0];
        for (int q = 0; q < SPH_DIM; q++)
            v += (sph_real)(r[mdbc_axes[q]] - g[mdbc_axes[q]]) * x[q + 1];
    }
    *rho = v < rho0 ? rho0 : v;
    /* no-slip: v_b = 2 v_wall - v_g in every component; free-slip only
     * along the axes the ghost is mirrored across (the wall's normals),
     * the tangential part as the ghost's */
    for (int q = 0; q < SPH_DIM; q++) {
        const int normal = m->mirrored[i] & (1u << q);
        vb[q] = free_slip && !normal ? vg[q] : R(2.0) * vw[q] - vg[q];
    }
    return how;
}

void mdbc_update(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
#pragma omp parallel
    {
        size_t a, b;
        sph_share(&run->shares, 0, (size_t)run->par.nb, &a, &b);
        for (size_t i = a; i < b; i++) {
            sph_real vb[SPH_DIM];
            (void)mdbc_state(run, i, &p->rho[i], vb);
            p->pvol[i] = p->m[i] / p->rho[i];
            eos_particle(run, i);
            p->u[i] = vb[0];
            SPH_3D(p->v[i] = vb[1];)
            p->w[i] = vb[SPH_DIM - 1];
        }
    }
}

void mdbc_restore(struct sph_run *run)
{
    struct sph_particles *p = &run->p;
    const struct sph_mdbc *m = &run->mdbc;
    for (size_t i = 0; i < (size_t)run->par.nb; i++) {
        p->u[i] = m->wall_u[i];
        SPH_3D(p->v[i] = m->wall_v[i];)
        p->w[i] = m->wall_w[i];
    }
}

void mdbc_free(struct sph_run *run)
{
    struct sph_mdbc *m = &run->mdbc;
    free(m->gx);
    free(m->gz);
    free(m->wall_u);
    free(m->wall_w);
    free(m->mirrored);
    SPH_3D(free(m->gy); free(m->wall_v);)
    *m = (struct sph_mdbc){0};
}

/* The box container's sides: low and high along each horizontal axis, the
 * floor; an interface half a layer inside a side's innermost layer. */
enum sph_status mdbc_setup(struct sph_run *run, struct sph_err *err)
{
    struct sph_params *k = &run->par;
    const struct sph_particles *p = &run->p;
    const size_t nb = (size_t)k->nb;
    if (SPH_OPT(run, mdbc) == MDBC_NONE)
        return SPH_OK;
    if (SPH_OPT(run, boundary) != BOUNDARY_DYNAMIC)
        return sph_fail(err, SPH_EINPUT,
                        "%s/PHYSICS: mdbc: needs dynamic boundaries (iBC = 2), the case has "
                        "repulsive walls",
                        run->dir);
    if (k->nb != k->nbf || SPH_OPT(run, periodic_x))
        return sph_fail(err, SPH_EINPUT,
                        "%s/PHYSICS: mdbc: with %s: not implemented yet", run->dir,
                        k->nb != k->nbf ? "moving boundaries" : "x-periodicity");
    if (nb == 0)
        return sph_fail(err, SPH_EINPUT, "%s/PHYSICS: mdbc: the case has no boundary particles",
                        run->dir);
    /* axis 0 x, 1 y (3D), 2 z: the spacing along each */
    const double sp[3] = {(double)k->dx0, SPH_3D((double)k->dy0) SPH_2D(0), (double)k->dz0};
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < nb; i++) {
        const double r[3] = {(double)p->x[i], SPH_3D((double)p->y[i]) SPH_2D(0), (double)p->z[i]};
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], r[a]);
            hi[a] = fmax(hi[a], r[a]);
        }
    }
    /* a side's particles lie within `band` of it. Its layers are `layer`
     * apart (the innermost to the next, from the side's own particles, not
     * the corners it shares with the others: half a spacing for the
     * generator's staggered layers, a spacing for a simple lattice); each
     * layer stands for a slab that thick, so the interface lies half a
     * layer inside the innermost. */
    const int sides = 2 * SPH_DIM - 1; /* x-, x+, [y-, y+,] floor */
    int axis[5], dir[5];
    double at[5], inner[5], next[5], band[5], layer[5], face[5];
    for (int s = 0; s < sides; s++) {
        axis[s] = s == sides - 1 ? 2 : mdbc_axes[s / 2];
        dir[s] = s == sides - 1 ? 1 : s % 2 == 0 ? 1 : -1; /* into the fluid */
        at[s] = dir[s] > 0 ? lo[axis[s]] : hi[axis[s]];
        /* thick enough for the kernel (with a layer to spare) */
        band[s] = fmax(2.51 * sp[axis[s]], 2.0 * (double)k->h + sp[axis[s]]);
        inner[s] = at[s];
    }
    for (int pass = 0; pass < 2; pass++) {
        for (int s = 0; s < sides; s++)
            next[s] = at[s];
        for (size_t i = 0; i < nb; i++) {
            const double r[3] = {(double)p->x[i], SPH_3D((double)p->y[i]) SPH_2D(0),
                                 (double)p->z[i]};
            int on = 0, side = -1;
            for (int s = 0; s < sides; s++)
                if (dir[s] * (r[axis[s]] - at[s]) <= band[s]) {
                    on++;
                    side = s;
                }
            if (!on)
                return sph_fail(err, SPH_EINPUT,
                                "%s/PHYSICS: mdbc: boundary particle at (%g, %g%s%g) is not on a "
                                "side of a box container: ghost nodes for other boundaries are "
                                "not implemented yet",
                                run->dir, r[0], SPH_DIM == 3 ? r[1] : r[2],
                                SPH_DIM == 3 ? ", " : "", SPH_DIM == 3 ? r[2] : 0.0);
            if (on != 1)
                continue;
            const double d = dir[side] * (r[axis[side]] - inner[side]);
            if (pass == 0 && d > 0)
                inner[side] = r[axis[side]];
            /* the next layer: the innermost coordinate short of the
             * innermost by more than rounding */
            if (pass == 1 && d < -1e-3 * sp[axis[side]] &&
                dir[side] * (r[axis[side]] - next[side]) > 0)
                next[side] = r[axis[side]];
        }
    }
    /* the boundary must fill the kernel's support behind the interface (to
     * within half a layer), or the fluid there has too few neighbours for
     * the pressure the ghosts give it to hold it (the legacy's two
     * staggered layers are half a spacing thick: DBC's own density rise
     * holds the fluid there, mDBC's does not) */
    static const char *side_name[5] = {"x = min", "x = max", SPH_3D("y = min", "y = max", ) "floor"};
    for (int s = 0; s < sides; s++) {
        layer[s] = dir[s] * (inner[s] - next[s]);
        if (!(layer[s] > 0))
            layer[s] = sp[axis[s]]; /* one layer: refused below */
        face[s] = inner[s] + dir[s] * 0.5 * layer[s];
        const double thick = dir[s] * (face[s] - at[s]) + 0.5 * layer[s];
        if (thick < 2.0 * (double)k->h - 0.5 * layer[s])
            return sph_fail(err, SPH_EINPUT,
                            "%s/PHYSICS: mdbc: the boundary at the %s side is %.4g m thick behind "
                            "its interface, the kernel reaches 2h = %.4g m: mDBC needs layers of "
                            "boundary particles covering it (the legacy generator's two staggered "
                            "layers do not: more with sphgen's domain.boundary_layers, or use "
                            "dynamic boundaries)",
                            run->dir, side_name[s], thick, 2.0 * (double)k->h);
    }
    struct sph_mdbc *m = &run->mdbc;
    m->gx = malloc(nb * sizeof *m->gx);
    m->gz = malloc(nb * sizeof *m->gz);
    m->wall_u = malloc(nb * sizeof *m->wall_u);
    m->wall_w = malloc(nb * sizeof *m->wall_w);
    m->mirrored = malloc(nb * sizeof *m->mirrored);
    SPH_3D(m->gy = malloc(nb * sizeof *m->gy); m->wall_v = malloc(nb * sizeof *m->wall_v);)
    if (!m->gx || !m->gz || !m->wall_u || !m->wall_w ||
        !m->mirrored SPH_3D(|| !m->gy || !m->wall_v)) {
        mdbc_free(run);
        return sph_fail(err, SPH_EFAIL, "out of memory");
    }
    for (size_t i = 0; i < nb; i++) {
        double r[3] = {(double)p->x[i], SPH_3D((double)p->y[i]) SPH_2D(0), (double)p->z[i]};
        double g[3] = {r[0], r[1], r[2]};
        m->mirrored[i] = 0;
        /* mirrored across each face it lies behind: a corner's particle
         * across both, a wall's particle next to the floor's fluid only
         * across the wall's */
        for (int s = 0; s < sides; s++) {
            if (!(dir[s] * (r[axis[s]] - face[s]) < 0))
                continue;
            g[axis[s]] = 2 * face[s] - r[axis[s]];
            /* bit q: mirrored along the velocity's component q */
            m->mirrored[i] |= (unsigned char)(1u << (s == sides - 1 ? SPH_DIM - 1 : s / 2));
        }
        m->wall_u[i] = p->u[i];
        SPH_3D(m->wall_v[i] = p->v[i];)
        m->wall_w[i] = p->w[i];
        m->gx[i] = (sph_pos)g[0];
        SPH_3D(m->gy[i] = (sph_pos)g[1];)
        m->gz[i] = (sph_pos)g[2];
    }
    return SPH_OK;
}
