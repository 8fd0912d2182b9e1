/* The container walls (GENERATOR_SPEC.md §5.2): of a box (left, right,
 * bottom) and of a beach (left unless a paddle stands there, right, flat
 * bed, sloping bed). Dynamic boundaries get two staggered layers; repulsive
 * boundaries one layer with neighbour pointers along the wall. */
#include <math.h>

#include "gen.h"

/* ---- More layers (YAML domain.boundary_layers, a box with a flat floor,
 * case_check_boundary_layers): in half spacings (a, b) = (2x/dx, 2z/dz) the
 * legacy's two layers are points of the lattice a = b (mod 2): a wall's
 * layer l is the column a = -l (left) or 2N + l (right) from b = -l up,
 * the bed's layer l the row b = -l over 2 - l <= a <= 2N - 2 + l. Layers 0
 * and 1 are the legacy's own; layers 2 and on continue the lattice
 * outwards and fill the corners between them. Each side's layers 2 and on
 * follow its legacy layers in the file. Each end wall also takes the
 * column next to it, a = 1 and a = 2N - 1 (odd b, 1 <= b <= 2L - 1): the
 * legacy leaves them empty between its inner layers and a fill from
 * XMin = dx to XMax = LX - dx (whose columns run over 2 <= a <= 2N - 2),
 * while the bed's b = 1 row holds fluid. mDBC's interface lies half a
 * layer inside the innermost one: an empty column there is a gap the
 * fluid slumps into, and with it a still tank circulates. */

static int layers(const struct gen *g)
{
    return g->c->boundary_layers > 2 ? g->c->boundary_layers : 2;
}

static int emit_half(struct gen *g, long a, long b)
{
    return gen_emit(g, (double)a * 0.5 * g->dx, (double)b * 0.5 * g->dz, 0, 0) ? 0 : -1;
}

/* the column a from b = -l to the wall's top (2L, or 2L - 1 off the lattice's parity) */
static int wall_layer(struct gen *g, long a, int l)
{
    for (long b = -l; b <= 2L * g->L; b += 2)
        if (emit_half(g, a, b))
            return -1;
    return 0;
}

static int bed_layer(struct gen *g, int l)
{
    for (long a = 2 - l; a <= 2L * g->N - 2 + l; a += 2)
        if (emit_half(g, a, -l))
            return -1;
    return 0;
}

void gen_link(struct gen *g, int nn, int prev, int next)
{
    g->p.prev[nn - 1] = prev;
    g->p.next[nn - 1] = next;
}

void gen_link_along(struct gen *g, int nn, int first, int last, int forward)
{
    if (forward) {
        if (first)
            gen_link(g, nn, nn, nn + 1);
        else if (last)
            gen_link(g, nn, nn - 1, nn);
        else
            gen_link(g, nn, nn - 1, nn + 1);
    } else {
        if (first)
            gen_link(g, nn, nn + 1, nn);
        else if (last)
            gen_link(g, nn, nn, nn - 1);
        else
            gen_link(g, nn, nn + 1, nn - 1);
    }
}

/* x = 0, k = 0..L */
static int left_wall(struct gen *g)
{
    const int L = g->L;
    if (g->c->boundary == 2) {
        for (int k = 0; k <= L; k++)
            if (!gen_emit(g, 0.0, k * g->dz, 0, 0))
                return -1;
        for (int k = 0; k <= L; k++)
            if (!gen_emit(g, -0.5f * g->dx, (k - 0.5f) * g->dz, 0, 0))
                return -1;
        for (int l = 2; l < layers(g); l++)
            if (wall_layer(g, -l, l))
                return -1;
        for (long b = 1; layers(g) > 2 && b <= 2L * L - 1; b += 2)
            if (emit_half(g, 1, b))
                return -1;
    } else if (g->c->boundary == 1) {
        for (int k = 0; k <= L; k++) {
            int nn = gen_emit(g, 0.0, k * g->dz, 0, 0);
            if (!nn)
                return -1;
            if (k == 0)
                gen_link(g, nn, nn + 1, nn);
            else if (k == L)
                gen_link(g, nn, nn, nn - 1);
            else
                gen_link(g, nn, nn + 1, nn - 1);
        }
    }
    return 0;
}

/* x = N dx, from the bed (which rises from n0 dx with slope beta) up to L */
static int right_wall(struct gen *g, int n0, float beta)
{
    const int N = g->N, L = g->L;
    float hk = (float)((double)(N - n0) * g->dx * tanf(beta));
    int lini = (int)lround(hk / g->dz);
    if (g->c->boundary == 2) {
        for (int k = lini; k <= L; k++)
            if (!gen_emit(g, N * g->dx, k * g->dz, 0, 0))
                return -1;
        for (int k = lini; k <= L; k++)
            if (!gen_emit(g, (N + 0.5f) * g->dx, (k - 0.5f) * g->dz, 0, 0))
                return -1;
        for (int l = 2; l < layers(g); l++)
            if (wall_layer(g, 2L * N + l, l))
                return -1;
        for (long b = 1; layers(g) > 2 && b <= 2L * L - 1; b += 2)
            if (emit_half(g, 2L * N - 1, b))
                return -1;
    } else if (g->c->boundary == 1) {
        for (int k = lini; k <= L; k++) {
            int nn = gen_emit(g, N * g->dx, k * g->dz, 0, 0);
            if (!nn)
                return -1;
            if (k == lini)
                gen_link(g, nn, nn, nn + 1);
            else if (k == L)
                gen_link(g, nn, nn - 1, nn);
            else
                gen_link(g, nn, nn - 1, nn + 1);
        }
    }
    return 0;
}

/* The bed from n0 dx to n dx rising with slope beta. Dynamic boundaries:
 * the inner layer leaves out both ends (the walls, or the neighbouring
 * bed, hold them) unless periodic in x; the outer layer is offset by half
 * a spacing. Repulsive boundaries run over [ns, nf], which the caller
 * gives (the legacy's beach uses int, not nint, there). */
static int bed(struct gen *g, int n0, int n, float beta, int ns, int nf)
{
    const float tb = tanf(beta);
    if (g->c->boundary == 2) {
        int iend = g->c->periodic[0] == 1 ? n : n - 1;
        for (int i = n0 + 1; i <= iend; i++)
            if (!gen_emit(g, i * g->dx, (i - n0) * g->dx * tb + 0.0f, 0, 0))
                return -1;
        for (int i = n0; i <= n - 1; i++)
            if (!gen_emit(g, (i + 0.5f) * g->dx, (i - n0) * g->dx * tb + 0.0f - 0.5f * g->dz, 0, 0))
                return -1;
        for (int l = 2; l < layers(g); l++)
            if (bed_layer(g, l))
                return -1;
    } else if (g->c->boundary == 1) {
        for (int i = ns; i <= nf; i++) {
            int nn = gen_emit(g, i * g->dx, (i - ns) * g->dx * tb + 0.0f, 0, 0);
            if (!nn)
                return -1;
            if (i == ns)
                gen_link(g, nn, nn, nn + 1);
            else if (i == nf)
                gen_link(g, nn, nn - 1, nn);
            else
                gen_link(g, nn, nn - 1, nn + 1);
        }
    }
    return 0;
}

/* ---- 3D (dynamic boundaries): the box's five faces, each two staggered
 * layers, in the legacy SPHysicsgen_3D's order (../shared/legacy/3d/Case5):
 * front (y = 0) inner then outer layer, back (y = M dy) inner then outer,
 * left (x = 0), right (x = N dx), bottom (z = bed). The inner layer of a
 * side face holds its grid points from one end of the face to the other;
 * the outer layer lies half a spacing outside, at the centres of the inner
 * layer's cells, from half a spacing below the bed. The bottom's inner
 * layer runs over x = 0 .. (N-1) dx (the legacy leaves out x = N dx there,
 * and keeps x = 0, which the left wall holds too).
 *
 * The bed rises with the floor inclinations beta (along x) and tita (along
 * y): bed(x, y) = x tan(beta) + y tan(tita); a side face starts at the
 * grid row nearest the bed below it. Case5 has a flat floor: the rules for
 * an inclined 3D floor are ours (the legacy's are not documented). */

static double bed3(const struct gen *g, double x, double y)
{
    return x * tanf(g->beta) + y * tanf(g->tita);
}

/* A face x = const (axis 0) or y = const (axis 1) at position `at`, with
 * `n` grid spacings along its other horizontal axis; the outer layer at
 * `out`. */
static int side_face(struct gen *g, int axis, double at, double out, int n)
{
    const double dx = g->dx, dy = g->dy, dz = g->dz;
    const double d = axis == 0 ? dy : dx;
    const int L = g->L;
    for (int a = 0; a <= n; a++) {
        const double s = a * d;
        const double x = axis == 0 ? at : s, y = axis == 0 ? s : at;
        for (int k = (int)lround(bed3(g, x, y) / dz); k <= L; k++)
            if (!gen_emit3(g, x, y, k * dz, 0, 0, 0))
                return -1;
    }
    for (int a = 0; a < n; a++) {
        const double s = (a + 0.5f) * d;
        const double x = axis == 0 ? out : s, y = axis == 0 ? s : out;
        for (int k = (int)lround(bed3(g, x, y) / dz); k <= L; k++)
            if (!gen_emit3(g, x, y, (k - 0.5f) * dz, 0, 0, 0))
                return -1;
    }
    return 0;
}

static int bottom3(struct gen *g)
{
    const double dx = g->dx, dy = g->dy, dz = g->dz;
    for (int i = 0; i < g->N; i++)
        for (int j = 0; j <= g->M; j++)
            if (!gen_emit3(g, i * dx, j * dy, bed3(g, i * dx, j * dy), 0, 0, 0))
                return -1;
    for (int i = 0; i < g->N; i++)
        for (int j = 0; j < g->M; j++) {
            const double x = (i + 0.5f) * dx, y = (j + 0.5f) * dy;
            if (!gen_emit3(g, x, y, bed3(g, x, y) - 0.5f * dz, 0, 0, 0))
                return -1;
        }
    return 0;
}

static int container3(struct gen *g)
{
    const struct sph_case *c = g->c;
    const double dx = g->dx, dy = g->dy;
    if (c->periodic[1] != 1 && (side_face(g, 1, 0.0, -0.5f * dy, g->N) ||
                                side_face(g, 1, g->M * dy, (g->M + 0.5f) * dy, g->N)))
        return -1;
    if (c->periodic[0] != 1) {
        if (c->no_left_wall != 1 && side_face(g, 0, 0.0, -0.5f * dx, g->M))
            return -1;
        if (side_face(g, 0, g->N * dx, (g->N + 0.5f) * dx, g->M))
            return -1;
    }
    if (c->periodic[2] != 1 && bottom3(g))
        return -1;
    return 0;
}

int gen_container(struct gen *g)
{
    const struct sph_case *c = g->c;
    if (g->dim == 3)
        return container3(g);
    if (c->periodic[0] != 1 && (left_wall(g) || right_wall(g, 0, g->beta)))
        return -1;
    if (c->periodic[2] != 1 && bed(g, 0, g->N, g->beta, 0, g->N))
        return -1;
    return 0;
}

int gen_beach_container(struct gen *g)
{
    const struct sph_case *c = g->c;
    /* the end of the flat bed for repulsive boundaries: int, not nint */
    const int nflat = (int)(c->flat_length / g->dx);
    if (c->wavemaker_answer != 1 && left_wall(g))
        return -1;
    if (right_wall(g, g->N1, g->beta) || bed(g, 0, g->N1, 0.0f, 0, nflat))
        return -1;
    if (g->beta > 0 && bed(g, g->N1, g->N, g->beta, nflat + 1, g->N))
        return -1;
    return 0;
}
