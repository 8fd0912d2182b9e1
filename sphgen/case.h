/* The case model: everything a case says, independent of its syntax.
 *
 * The legacy Case-file reader (case_legacy.c) fills it, a YAML reader will
 * fill the same structure, and the generator only ever sees this. Field
 * types follow the legacy generator (GENERATOR_SPEC.md §1.1): values it
 * holds in single precision are float, positions and spacings double, so
 * that generation can reproduce its arithmetic exactly. Every record keeps
 * the source line it came from, for messages. */
#ifndef SPH_CASE_H
#define SPH_CASE_H

#include <stddef.h>
#include <stdio.h>

#include "io_ini_pos_vel.h"
#include "io_physics.h"
#include "sph_array.h"

enum case_geometry { GEOM_BOX = 1, GEOM_BEACH = 2, GEOM_EXTERNAL = 3 };
enum case_initial { INIT_SET = 1, INIT_FILL = 2, INIT_DROP = 3 };
enum case_obstacle_shape { OBST_RECT = 1, OBST_TRAPEZOID = 2 };
enum case_body_type { BODY_SQUARE = 1, BODY_ANTIFER = 2 };

struct case_wall {
    double x;    /* position */
    double ztop; /* top of the wall */
    int line;
};

struct case_obstacle {
    int shape; /* enum case_obstacle_shape */
    int line;
    /* rectangle / parallelogram */
    int kind;  /* 1 solid, 2 hollow */
    int ndens; /* refinement: spacing dx/ndens */
    double xmin, xmax, zmin, zmax;
    double ymin, ymax; /* 3D: the y range (rectangle and trapezoid) */
    float slope_deg; /* side inclination, 90 = vertical */
    /* trapezoid: foot left, top left, top right, foot right */
    float tx[4], tz[4];
};

struct case_wave_component {
    float amplitude; /* type 1 only; 0 otherwise */
    float stroke;    /* types 2 and 3 */
    float period, phase, t_initial;
};

struct case_wavemaker {
    int type; /* 1 piston, 2 piston-flap, 3 piston with prescribed motion */
    float x_centre;
    float swl;         /* still-water level at the paddle (types 2, 3) */
    float flap_length; /* depth of the hinge below the bed (type 2) */
    char file_name[41]; /* motion file (type 3) */
    float x_start_file; /* type 3: the x of the motion file's first record (case_load.c) */
    double zmin, zmax;
    double ymin, ymax; /* 3D */
    float t_start;
    int nfreq;
    struct case_wave_component *freq;
    int line;
};

struct case_gate {
    double x;
    double zmin, zmax;
    float vx, vz;
    float t_start;
    int line;
};

struct case_wedge {
    float big_delta;       /* block top above the still-water level */
    float specific_weight; /* read, unused by the legacy code */
    float length, height, width;
    double dxw, dzw; /* spacing on the wedge (repulsive boundaries only) */
    double dyw;      /* 3D */
    int line;
};

/* A file the solver reads by name from the run directory (a paddle's or
 * the wedge's motion table): sphgen writes a copy beside its outputs. */
struct case_carried {
    char name[256];
    char *text;
    size_t len;
};

struct case_body {
    int type; /* enum case_body_type */
    float xdim, zdim;                       /* square */
    float antifer_bottom, antifer_top, antifer_height; /* antifer */
    float specific_weight;
    float x_bottom_left, z_bottom_left;
    float x_cog_shift, z_cog_shift;
    float u, w;
    float angle_deg, omega;
    float friction;
    int line;
};

struct case_fill {
    double xmin, xmax, zmin, zmax;
    int line;
    double ymin, ymax; /* 3D */
};

struct case_set_particle {
    double x, z;
    float u, w;
};

struct case_drop {
    double xc, zc, radius;
    float u, w;
    int line;
};

struct case_solitary_wave {
    double xmin, xmax;
    float ymin, ymax; /* a 3-D leftover, unused */
    double zmin;
    float depth, amplitude, x_crest;
    int line;
};

/* A growable array of T. */
#define CASE_ARRAY(T)                                                                          \
    struct {                                                                               \
        size_t n, cap;                                                                     \
        T *v;                                                                              \
    }

struct sph_case {
    char source[256]; /* input name, for messages */

    /* options */
    int restart;            /* 0 new, 1 restart, 2 new + checkpoints, 3 restart + checkpoints */
    int kernel;             /* 1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland */
    int integrator;         /* 1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman */
    int verlet_period;      /* Verlet: steps between Euler steps */
    int density_filter;     /* as entered: 0 none, 1 Shepard, 2 MLS */
    int filter_period;      /* steps between filter passes */
    int kernel_correction;  /* 0 none, 1 kernel correction, 2 gradient correction */
    int viscosity;          /* 1 artificial, 2 laminar, 3 laminar + SPS */
    float viscosity_value;  /* alpha, or kinematic viscosity */
    int vorticity;          /* 1 = write vorticity */
    int eos;                /* 1 Tait, 2 ideal gas, 3 Morris */
    float h_swl;            /* depth used for the speed of sound */
    float sound_coef;       /* speed-of-sound coefficient (EoS 1, 3) */
    float thermal_energy;   /* initial thermal energy (EoS 2) */
    int boundary;           /* 1 repulsive, 2 dynamic */
    float wall_viscosity;   /* repulsive boundaries */
    int dbc_period;         /* dynamic boundaries: correction period (1 = none) */
    int geometry;           /* enum case_geometry */
    int lattice;            /* 1 SC, 2 BCC */

    int dim; /* 2 or 3 (case_init: 2) */

    /* domain (box and beach) */
    float lx, lz;
    double dx, dz;
    float ly;          /* 3D: width */
    double dy;         /* 3D */
    float slope_y_deg; /* 3D box: floor inclination in y (the legacy's tita) */
    float slope_deg;   /* box floor inclination / beach slope */
    float flat_length; /* beach: length of the flat part */
    int periodic[3];   /* x, y, z */
    /* beyond the legacy (YAML domain.boundary_layers): the container's
     * walls and bed as this many layers of the boundary lattice; 0 or 2 is
     * the legacy's two staggered layers */
    int boundary_layers;

    /* The first answer to each "add ...?" question: the legacy writes it
     * into the feature files (1 = yes, anything else = no). */
    int wall_answer, obstacle_answer, wavemaker_answer, gate_answer, wedge_answer, body_answer;
    /* 3D box: "if a wavemaker will be added, the left wall is not needed"
     * (1 = leave it out), and the walls with a slot or a round hole */
    int no_left_wall, slot_wall_answer, hole_wall_answer;
    int last_obstacle_shape; /* 0 when none */

    CASE_ARRAY(struct case_wall) walls;
    CASE_ARRAY(struct case_obstacle) obstacles;
    CASE_ARRAY(struct case_wavemaker) wavemakers;
    CASE_ARRAY(struct case_gate) gates;
    CASE_ARRAY(struct case_body) bodies;
    int has_wedge;
    struct case_wedge wedge;
    CASE_ARRAY(struct case_carried) carried; /* case_load_files */

    /* geometry 3: the particles of INI_POS_VEL and where it was found
     * (case_load.c) */
    struct sph_ini_pos_vel external;
    char external_path[4096];

    /* initial fluid */
    int initial;             /* box: enum case_initial */
    int correct_pressure;    /* hydrostatic pressure on the boundaries */
    CASE_ARRAY(struct case_fill) fills; /* box fill regions */
    CASE_ARRAY(struct case_set_particle) set_particles;
    struct case_drop drop;
    /* beach */
    int fill_flat, fill_slope, add_wave;
    struct case_fill beach_flat, beach_slope;
    struct case_solitary_wave wave;

    /* time and numerics */
    float tmax, out, trec_ini;
    float dtrec_det, t_sta_det, t_end_det;
    float dt;
    int variable_dt;
    float cfl;
    float h_coefficient; /* h = coefficient * sqrt(dx^2 + dz^2), in 3D + dy^2 */
    int riemann;         /* 0 none, 1 conservative, 2 non-conservative */
    int tvd;
    float beta_lim;

    /* the legacy build choices */
    int compiler;  /* accepted and ignored */
    int precision; /* positions: 1 single, 2 double */

    /* beyond the legacy: YAML's physics mapping, written to PHYSICS when
     * any axis is set (a Case file leaves it at the defaults: none) */
    struct sph_physics physics;

    /* source lines of records referred to by later checks */
    struct {
        int geometry, lattice, initial, spacing, box, boundary, kernel, integrator, filter,
            kernel_correction, viscosity, eos, riemann, precision, coefficient, time_step, out,
            no_left_wall, slot_wall, hole_wall;
    } line;
};

void case_init(struct sph_case *c);
void case_free(struct sph_case *c);

/* The files a case refers to without naming a path: INI_POS_VEL (external
 * geometry), the motion files of type-3 paddles and the sliding wedge's
 * motion table (Benchmark_4_run30.txt, which the legacy's solver reads).
 * Each is looked up in the current directory, then beside the case file
 * (case_path; NULL for standard input); notes (may be NULL) says which was
 * used. A missing or malformed file is SPH_EINPUT naming the case line and
 * the file, except the wedge's table, which only the solver needs: its
 * absence is a warning on stderr. The motion files are kept in
 * c->carried for the outputs. */
enum sph_status case_load_files(struct sph_case *c, const char *case_path, FILE *notes,
                                struct sph_err *err);

/* Appends a zeroed element to a CASE_ARRAY; returns it, or NULL when out
 * of memory (the array is then unchanged). */
#define CASE_PUSH(arr) SPH_PUSH((arr).v, (arr).n, (arr).cap)

/* The density filter actually used: a Riemann solver switches it off. */
int case_effective_filter(const struct sph_case *c);

#endif
