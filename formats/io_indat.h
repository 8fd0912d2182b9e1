/* INDAT: the run data the solver reads, 47 lines of one value each, in the
 * exact order the legacy getdata reads them (GENERATOR_SPEC.md §6.3,
 * SOLVER_SPEC.md §1.2). */
#ifndef SPH_IO_INDAT_H
#define SPH_IO_INDAT_H

#include "fields.h"

struct sph_indat {
    int i_kernel;          /* 1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland */
    int i_algorithm;       /* 1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman */
    int i_densityFilter;   /* 0 none, 1 Shepard, 2 MLS */
    int i_viscos;          /* 1 artificial, 2 laminar, 3 laminar + SPS */
    int iBC;               /* 1 repulsive (Monaghan-Kos), 2 dynamic (Dalrymple) */
    int i_periodicOBs[3];  /* periodic in x, y, z */
    int lattice;           /* 1 SC, 2 BCC */
    int i_EoS;             /* 1 Tait, 2 ideal gas, 3 Morris */
    float h_SWL;
    float B;
    float gamma;
    float coef;
    float eps;
    float rho0;
    float viscos_val;
    float visc_wall;
    float vlx, vly, vlz;
    double dx, dy, dz; /* written ES13.7; the generator holds them in double */
    float h;
    int np, nb, nbf;
    int ivar_dt;
    float dt, tmax, out, trec_ini, dtrec_det, t_sta_det, t_end_det;
    int i_restartRun;
    float CFL_number;
    float TE0;
    int i_kernelcorrection;
    int iRiemannSolver;
    int iTVD;
    float beta_lim;
    int i_vort;
    int ndt_VerletPerform;
    int ndt_FilterPerform;
    int ndt_DBCPerform;
};

#define IO_INDAT_NFIELDS 47
extern const struct io_field io_indat_fields[IO_INDAT_NFIELDS];

void io_indat_write(struct strbuf *sb, const struct sph_indat *d);
/* Reads INDAT text; `name` is used in messages. Lines after the 47th are
 * ignored, as the legacy solver ignores them. */
enum sph_status io_indat_read(const char *text, size_t len, const char *name,
                              struct sph_indat *d, struct sph_err *err);
/* The same, also giving the line of each field (IO_INDAT_NFIELDS ints). */
enum sph_status io_indat_read_lines(const char *text, size_t len, const char *name,
                                    struct sph_indat *d, int *lines, struct sph_err *err);

#endif
