/* The state of one run: parameters, particles (structure of arrays), cell
 * lists, clocks and output bookkeeping. Every solver function takes the run
 * as its first argument; there is no other state. */
#ifndef SPH_RUN_H
#define SPH_RUN_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdio.h>

#include "io_indat.h"
#include "io_physics.h"
#include "options.h"
#include "shares.h"
#include "sph_error.h"
#include "sph_real.h"

/* Constants of the run, from INDAT and derived from it in the order the
 * legacy getdata computes them (SOLVER_SPEC.md §1.3). */
struct sph_params {
    int np, nb, nbf, nbfm; /* particle ranges: 1..nbf fixed, ..nb moving, ..np fluid */
    int nstart;            /* first particle integrated: 1 (dynamic) or nb+1 */
    int lattice;
    int variable_dt;
    int restart;
    int vorticity;
    sph_real h_swl, B, gamma, coef, eps, rho0, viscos_val, visc_wall;
    sph_real xsph_eps; /* the XSPH sums' factor in the rates: eps, or 1 with KC */
    sph_real vlx, vlz, dx0, dz0;
    SPH_3D(sph_real vly, dy0;)
    sph_real h, dt_initial, tmax, out, trec_ini, dtrec_det, t_sta_det, t_end_det;
    sph_real cfl;
    /* derived */
    sph_real g, grx, grz;
    SPH_3D(sph_real gry;)
    sph_real cs0;
    int i_gamma;
    sph_real vnorm_mass;
    sph_real pi;                                    /* (float)(4 atan 1) in float builds */
    sph_real one_over_beta_coef, one_over_beta_coef2; /* repulsive walls: 1/beta, 1/beta^2 */
    sph_real two_h, h2, fourh2, eta2, one_over_h, one_over_2h;
    /* kernel constants (only those of the chosen kernel are set) */
    sph_real a2, aa, f1, b1, e1, a24, c1, d1, c2, awen, bwen;
    sph_real adh;        /* W(0), the self contribution */
    sph_real od_wdeltap; /* 1/W(dp) of the tensile correction */
    int tensile;         /* Gaussian and cubic kernels apply it */
    /* the sub-particle-scale model (SOLVER_SPEC.md §1.3 item 11) */
    sph_real smag, two_thirds, blin_const;
    /* the Riemann formulations (SOLVER_SPEC.md §9.8): MUSCL reconstruction
     * (iTVD = 1) with the beta-minmod limiter's beta */
    int tvd;
    sph_real beta_lim;
    /* density diffusion (diffusion/density_diffusion.h): 8 delta h c0; the
     * hydrostatic correction's rho0 g / B (0: Molteni's, none) and the
     * series of (1 + x)^(1/gamma) - 1, c[k] the coefficient of x^(k+1) */
    sph_real dd_delta, dd_coef, dd_a;
    sph_real dd_series[16];
    int dd_dsph; /* 1: delta-SPH's, with the renormalised gradients (density_gradient.h) */
    /* 1 with dynamic boundaries without mDBC: a fluid particle with a
     * boundary particle within 2h takes no diffusion (dd_inner) */
    int dd_walls;
    sph_real shift_coeff; /* particle shifting's A (shifting/shifting.h) */
};

/* Particles, 0-based arrays; particle k of the legacy numbering is [k-1]. */
struct sph_particles {
    size_t n;
    sph_pos *x, *z, *xo, *zo;
    sph_real *u, *w, *uo, *wo;
    SPH_3D(sph_pos *y, *yo; sph_real *v, *vo;) /* the y axis (sph_dim.h) */
    sph_real *rho, *rhoo, *p, *cs, *m, *pvol, *pr;
    sph_real *te, *teo; /* thermal energy */
    /* accumulated in the interaction sweep; the integrator's rates are
     * formed from them on the fly (rates.h) */
    sph_real *ax, *az, *ar, *ate, *ux, *wx;
    SPH_3D(sph_real *ay, *vx;)
    /* only with the sub-particle-scale viscosity (NULL otherwise): the
     * velocity gradients the sweep accumulates (CSPH: sum_j V_j (u_j - u_i)
     * grad_i W), and the stresses tau/rho formed from them after each sweep
     * for the next one (viscosity/sps_stress.c) */
    sph_real *dudx, *dudz, *dwdx, *dwdz;
    sph_real *txx, *txz, *tzz;
    /* only with the integrators that keep a history (NULL otherwise):
     * Verlet, u, w, rho, e at the start of the previous step; Beeman, the
     * rates of u, w and rho of this step's first stage and the previous
     * step's */
    sph_real *u_prev, *w_prev, *rho_prev, *te_prev;
    sph_real *du_o, *dw_o, *drho_o, *du_m1, *dw_m1, *drho_m1;
    SPH_3D(sph_real *v_prev, *dv_o, *dv_m1;)
    /* only with vorticity output (i_vort = 1; NULL otherwise): the two
     * halves of du/dz - dw/dx, summed at the stages of output steps
     * (vorticity/vorticity.c) */
    sph_real *curl_a, *curl_b;
    /* only with the KC kernel correction (NULL otherwise): 1 / sum_j V_j W_ij
     * over the fluid (self included), the XSPH correction's normalisation,
     * which then turns ux, wx into eps ux / S (kernel_correction_kc.c) */
    sph_real *kc_scale;
    /* only with the KGC kernel-gradient correction (NULL otherwise): the
     * matrix M = -sum_j V_j grad W_ij (x) r_ij of every particle and the
     * L = M^-1 the force sweep applies to grad W on each side of a pair,
     * formed before every force sweep (kernel_correction_kgc.c) */
    sph_real *kgc_m11, *kgc_m12, *kgc_m21, *kgc_m22;
    sph_real *kgc_l11, *kgc_l12, *kgc_l21, *kgc_l22;
    /* only with delta-SPH density diffusion (NULL otherwise): the
     * renormalisation matrix's upper triangle and the density gradient's
     * sums, then the gradient itself (diffusion/density_gradient.h) */
    sph_real *dsph_xx, *dsph_xz, *dsph_zz, *dsph_gx, *dsph_gz;
    /* only with density diffusion beside dynamic boundaries (par.dd_walls;
     * NULL otherwise): 1 for a fluid particle with no boundary particle
     * within 2h, else 0, formed before every force sweep
     * (diffusion_inner, density_diffusion.h) */
    sph_real *dd_inner;
    SPH_3D(sph_real *dsph_xy, *dsph_yy, *dsph_yz, *dsph_gy;)
    /* only with particle shifting (NULL otherwise): grad C and div r of
     * every particle, between two steps (shifting/shifting.h) */
    sph_real *shift_cx, *shift_cz, *shift_div;
    SPH_3D(sph_real *shift_cy;)
    /* only with the conservative formulation (iRiemannSolver = 1; NULL
     * otherwise; SOLVER_SPEC.md §2.8): the conserved state of each particle,
     * its mass V rho (vrho; m stays the loaded mass, for the energies),
     * momentum V rho u, V rho w and total energy V E with E = rho (e +
     * |u|^2/2) (etot: E itself), their start-of-step copies, and the rate
     * of the volume (avol: allocated with the Riemann fields, as the
     * sweep's sums). Their rates reuse ar, ax, az, ate. */
    sph_real *vrho, *vrhou, *vrhow, *vte, *etot, *avol;
    sph_real *vol_o, *vrho_o, *vrhou_o, *vrhow_o, *vte_o;
    /* only with a Riemann formulation: the CSPH gradients (x and z) of the
     * four fields the MUSCL reconstruction extrapolates (conservative: rho,
     * rho u, rho w, E), summed by each force sweep (g*) and those of the
     * sweep before, which the reconstruction reads (go*); and the
     * momentum per volume rho u, rho w of each fluid particle, formed
     * before each sweep's pairs (every pair reads it). The
     * non-conservative formulation (iRiemannSolver = 2) reconstructs rho,
     * u, w and the thermal energy instead: its mu, mw, e gradients are
     * those of u, w and e; it reads 1/rho (orho), formed as mu. */
    sph_real *g_rho_x, *g_rho_z, *g_mu_x, *g_mu_z, *g_mw_x, *g_mw_z, *g_e_x, *g_e_z;
    sph_real *mu, *mw, *orho;
    sph_real *go_rho_x, *go_rho_z, *go_mu_x, *go_mu_z, *go_mw_x, *go_mw_z, *go_e_x, *go_e_z;
    int *flag; /* 1 inside the domain, 0 removed */
    /* Storage order: the default build keeps particles sorted by cell (for
     * memory locality and so that threads write disjoint memory); id[s] is
     * the 0-based index in the case of the particle stored in slot s, and
     * slot[k] the slot of particle k. Files are always in case order. */
    int *id, *slot;
    double *scratch; /* PARTICLES_PERMUTE_ROWS values per particle, for reordering */
    /* The density filters run between steps, when the sweep sums (ax ..
     * wx, pr) and the start-of-step copies (uo, wo, rhoo, teo) are dead:
     * their scratch lives there (filter_*.c), so no memory is spent on it. */
};

/* Particle fields the force sweep copies into cell-list order, where its
 * search gathers the pair inputs as it tests candidates
 * (pair/force_sweep.h; their values: pair/pair_terms.h VIEW_VALUE_*). A
 * body keeps the first n of them that its inputs need. */
#define SPH_VIEW_LIST(X)                                                                          \
    X(U) SPH_3D(X(V)) X(W) X(RHO) X(CS) X(PR) X(M) X(TR) X(TXX) X(TXZ) X(TZZ) X(PVOL) X(DGX)      \
    SPH_3D(X(DGY)) X(DGZ) X(DDI)
enum {
#define SPH_VIEW_ENUM(f) VIEW_##f,
    SPH_VIEW_LIST(SPH_VIEW_ENUM)
#undef SPH_VIEW_ENUM
    VIEW_FIELDS
};

/* Square cells of side 2h; two lists per cell (boundary, fluid), each in
 * ascending particle order (compressed rows, rebuilt at every refresh). */
enum { KIND_BOUNDARY = 0, KIND_FLUID = 1 };

struct sph_cells {
    int ncx, ncz, nct;        /* current grid */
    int ncy;                  /* cells along y: 1 in 2D */
    int ncxy;                 /* cells of one z layer (ncx ncy): the sweep's rows */
    int ncz_ini, nct_ini;     /* the grid at start-up */
    size_t cap;               /* allocated cells */
    sph_real xmin, zmin, zcontrol;
    SPH_3D(sph_real ymin;)
    int *start[2];            /* [cell] -> first entry in list; start[c+1] - start[c] = count */
    int *list[2];             /* 0-based particle indices */
    sph_pos *cx[2], *cz[2];   /* the positions in list order (pair_search.h) */
    SPH_3D(sph_pos *cy[2];)
    int nview;                /* fields of view[][] in use (0 .. VIEW_FIELDS) */
    /* the copies of the first nview_shared fields live in the force sums'
     * particle arrays (ax, ...: dead during a sweep whose sums go to the
     * records, pair/pair_records.h), a kind's list from its first slot;
     * the others in view_buf */
    int nview_shared;
    sph_real *view_buf[2][VIEW_FIELDS]; /* the copies, owned (NULL below nview_shared) */
    const sph_real *view[2][VIEW_FIELDS]; /* what the search reads: the copy, or the
                                           * particle array itself where the list
                                           * is in storage order (in_order) */
    int in_order[2];          /* 1 where list[kind][e] is the kind's first slot + e */
    int boundary_nct;         /* the grid size the boundary lists were built for */
    int *cell_of;             /* scratch: cell of each particle, -1 when not binned */
    int *sort_count;          /* the counting sort's per-cell counts (cap + 2) */
    int *sort_order;          /* and its new order of the slots (one per particle) */
    int count_threads;        /* threads that build the lists, at most */
    int *thread_count;        /* their per-cell counts (count_threads x (cap + 1)) */
    atomic_int *row_done;     /* 1 once the sweep has added all of a row's pairs (cap) */
    atomic_int *row_claim;    /* 1 once a thread has taken the row in this sweep (cap) */
    int acc_width;            /* doubles per particle record of the force sums, 0: none */
    double *acc;              /* those records (pair/pair_records.h), one per particle */
    size_t list_cap[2];
};

/* The ghost nodes of modified dynamic boundaries (boundary/mdbc.h), one
 * per boundary particle in storage order; NULL without mDBC. */
struct sph_mdbc {
    sph_pos *gx, *gz; /* each boundary particle's ghost node */
    SPH_3D(sph_pos *gy;)
    sph_real *wall_u, *wall_w; /* its velocity as the case gives it: the wall's */
    SPH_3D(sph_real *wall_v;)
    unsigned char *mirrored; /* bit q: its ghost mirrored along axis q (x, [y,] z) */
};

/* A moving object (objects/objects.h): boundary particles first..last
 * (1-based, case order) and the state of its kind's motion. */
struct sph_gate {
    sph_real vx, vz, t_start; /* file `gate` */
};

/* A wavemaker paddle (objects/paddle.h). The components are indexed
 * 1..nfreq as in the file, with a zero component 0 and a copy of the last
 * one at nfreq + 1 that starts at 100 tmax, as the legacy sets them up. */
struct sph_paddle {
    int type; /* 1 piston, 2 piston-flap, 3 prescribed motion */
    sph_real x_centre, swl, flap_length, stroke;
    int nfreq;
    sph_real *amp, *period, *t_start; /* [0 .. nfreq + 1], one allocation */
    int ind[2];                       /* the piston's current components */
    sph_pos *x0;                      /* the particles' x at start-up (piston) */
    size_t motion_n;                  /* type 3: the table (one allocation) */
    sph_real *motion_t, *motion_x, *motion_u;
};

/* The sliding wedge (objects/wedge.h): its motion table, in metres, and
 * its particles' start-up positions (x then z, rounded to working
 * precision as the legacy keeps them). */
struct sph_wedge {
    sph_real slope;   /* bslope: dz/dx of the bed it slides down */
    size_t n;         /* the table (one allocation) */
    sph_real *t, *x;  /* time and travel, m */
    sph_pos *x0, *z0; /* one allocation, x0 then z0 */
};

struct sph_object {
    int kind; /* enum sph_object_kind */
    int first, last;
    union {
        struct sph_gate gate;
        struct sph_paddle paddle;
        struct sph_wedge wedge;
    } u;
};

/* The state an object carries from step to step, for the resume
 * snapshot (objects_state): counters and position arrays it owns. */
struct sph_object_state {
    int *ints;
    size_t nints;
    sph_pos *pos;
    size_t npos;
};

struct sph_objects {
    struct sph_object *v;
    size_t n, cap;
};

/* Repulsive boundaries: the wall of each boundary particle, in case order
 * (boundary/normals.c); boundary particles occupy the storage slots below
 * nb, in an order of their own. */
struct sph_walls {
    size_t n;
    sph_real *xn, *zn, *xt, *zt; /* unit normal and tangent */
    sph_real *d_prev, *d_next;   /* spacings to the two neighbours */
    int *prev, *next;            /* the neighbours, 0-based (NORMALS.init) */
};

/* A floating body (objects/body.c; SOLVER_SPEC.md §9.4): boundary
 * particles first..last (1-based, case order) moving as one rigid body
 * under the fluid's forces, the other bodies' and walls' contact forces
 * and gravity. Its centre in position precision, as the legacy keeps it. */
struct sph_body {
    int first, last;
    sph_real mass, inertia;     /* per unit width */
    sph_real xdim, zdim, density, specific_weight, friction; /* as read, written back */
    sph_pos xc, zc, xc_old, zc_old;
    sph_real u, w, om, u_old, w_old, om_old;
    sph_real angle; /* turned about y since the start, rad, as Omega (+: x towards -z) */
    sph_real udot, wdot, omdot; /* force, then acceleration, of the last stage */
    /* the contact friction of the last sweep (boundary/monaghan_body.h) and
     * the other forces per particle in friction, for the next sweep */
    sph_real x_fric, z_fric, x_nonfric, z_nonfric;
    int n_fric;
};

/* The floating bodies of a run: body b owns particles v[b].first ..
 * v[b].last, after the prescribed moving boundaries (nbfm of them and the
 * fixed ones before). Per boundary particle k (case order, 0-based), of_k
 * its body (-1: none); per body particle k (index k - nbfm) its offset
 * from the body's centre, and in the default build its share of the
 * sweep's friction sums (summed per body in case order: deterministic for
 * any thread count). */
struct sph_bodies {
    size_t n;
    struct sph_body *v;
    int flag, nbfm; /* Floating_Bodies.txt's first two lines */
    int *of;
    sph_pos *xr, *zr;
    sph_real *fric_x, *fric_z;
    int *fric_n;
    sph_real u_parallel_max, one_over_u_parallel_max; /* the friction's sliding threshold */
};

struct sph_dt_info {
    sph_real dt1, dt2, dt_new; /* of the last variable-time-step call */
};

/* Progress reporting (report.c). */
struct sph_report {
    double t0, last;   /* wall clock at the start and at the last bar */
    long first_step, last_step;
    double last_time;  /* simulated time at the last bar */
    double first_time; /* simulated time at the start (a resumed run's: its snapshot's) */
    int tty, bar_shown;
    FILE *file; /* the run's log, sph.out (report.h) */
};

struct sph_run {
    char dir[4096];
    struct sph_options opt;
    struct sph_params par;
    struct sph_particles p;
    struct sph_cells cells;
    struct sph_objects objects;
    struct sph_walls walls;
    struct sph_bodies bodies;

    /* domain */
    sph_real xmax_container, xmin_container, zmin_container;
    SPH_3D(sph_real ymax_container, ymin_container;)
    sph_real zmax_ini, xtrash, ztrash;
    SPH_3D(sph_real ytrash;)

    /* clocks */
    sph_real time, dt;
    long itime;
    int ngrab, ngrabdet;
    sph_real grab_e, tdetail;
    int ipoute;
    sph_real visc_dt;
    struct sph_dt_info dtinfo;
    sph_real ddt_p, ddt_c;
    int nstep_dbc, idbc;
    int nstep_verlet; /* steps since Verlet's last Euler step */
    int moving_objects; /* any of gate / wavemaker / wedge / bodies */
    /* the rates of a stage in place of the SPH sweep (unit tests of the
     * integrators: an oscillator, a falling particle); NULL in runs */
    enum sph_status (*rates_hook)(struct sph_run *run, struct sph_err *err);
    long removed;       /* particles that left the domain */
    struct sph_shares shares; /* the threads' parts of the particles (shares.h) */

    /* resume (resume.h) */
    int resume;                /* --resume: continue from RESUME.bin */
    int resumed;               /* the state came from RESUME.bin */
    char *indat_text;          /* INDAT as read, kept in the snapshot */
    size_t indat_len;
    /* PHYSICS as the run has it (io_physics_write; empty without the
     * file), kept in the snapshot */
    char *physics_text;
    size_t physics_len;
    long long resume_dt_bytes; /* DT and ENERGY lengths at the snapshot */
    long long resume_energy_bytes;

    /* output */
    struct sph_indat indat; /* as read, for the HDF5 file's attributes */
    struct sph_physics physics; /* PHYSICS as read (the defaults without it) */
    struct sph_mdbc mdbc;
    int out_legacy;         /* PART_nnnn / DETPART_nnnn text files (--output legacy) */
    int out_hdf5;           /* snapshots in PART.h5 (--output hdf5) */
    struct io_h5 *h5;
    int quiet;
    int verbose;
    struct sph_report report;
    int trace; /* a PART file after every step */
    FILE *log; /* progress and messages (stdout) */
    char **written;
    size_t nwritten, written_cap;
};

#endif
