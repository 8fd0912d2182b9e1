/* The one spelling of a physics option: SPH_OPT(run, name).
 *
 * In the generic build it reads run->opt.name (options come from INDAT). In
 * a build specialised with -DSPH_OPTIONS_HEADER=/path/to/sph_options.h it is
 * the header's constant, so the compiler folds every branch on it. */
#ifndef SPH_SOLVER_OPTIONS_H
#define SPH_SOLVER_OPTIONS_H

/* named values, as in the generated header */
enum { KERNEL_GAUSSIAN = 1, KERNEL_QUADRATIC = 2, KERNEL_CUBIC = 3, KERNEL_WENDLAND = 5 };
enum { INTEGRATOR_PREDICTOR_CORRECTOR = 1, INTEGRATOR_VERLET = 2, INTEGRATOR_SYMPLECTIC = 3,
       INTEGRATOR_BEEMAN = 4 };
enum { FILTER_NONE = 0, FILTER_SHEPARD = 1, FILTER_MLS = 2 };
enum { VISCOSITY_ARTIFICIAL = 1, VISCOSITY_LAMINAR = 2, VISCOSITY_LAMINAR_SPS = 3 };
enum { EOS_TAIT = 1, EOS_IDEAL_GAS = 2, EOS_MORRIS = 3 };
enum { BOUNDARY_REPULSIVE = 1, BOUNDARY_DYNAMIC = 2 };

struct sph_options {
    int kernel;
    int integrator;
    int density_filter;
    int filter_period;
    int kernel_correction;
    int viscosity;
    int eos;
    int boundary;
    int dbc_period;
    int riemann;
    int periodic_x;
};

#ifdef SPH_OPTIONS_HEADER
#include SPH_OPTIONS_HEADER
#if SPH_OPTIONS_VERSION != 1
#error "sph_options.h: written by an sphgen this solver does not know (SPH_OPTIONS_VERSION)"
#endif
/* what this solver implements; a header asking for more stops the build */
#if SPH_KERNEL != 1 && SPH_KERNEL != 2 && SPH_KERNEL != 3 && SPH_KERNEL != 5
#error "sph_options.h: SPH_KERNEL is not a kernel this solver has"
#endif
#if SPH_INTEGRATOR != SPH_INTEGRATOR_PREDICTOR_CORRECTOR
#error "sph_options.h: only the predictor-corrector integrator is implemented"
#endif
#if SPH_VISCOSITY != SPH_VISCOSITY_ARTIFICIAL
#error "sph_options.h: only artificial viscosity is implemented"
#endif
#if SPH_EOS != SPH_EOS_TAIT
#error "sph_options.h: only the Tait equation of state is implemented"
#endif
#if SPH_BOUNDARY != SPH_BOUNDARY_DYNAMIC
#error "sph_options.h: only dynamic boundaries are implemented"
#endif
#if SPH_KERNEL_CORRECTION != SPH_KERNEL_CORRECTION_NONE || SPH_RIEMANN != SPH_RIEMANN_NONE
#error "sph_options.h: kernel corrections and Riemann solvers are not implemented"
#endif
#if SPH_PERIODIC_X || SPH_PERIODIC_Y || SPH_PERIODIC_Z
#error "sph_options.h: periodic boundaries are not implemented"
#endif
#define SPH_SPECIALISED 1
#define SPH_OPT_kernel SPH_KERNEL
#define SPH_OPT_integrator SPH_INTEGRATOR
#define SPH_OPT_density_filter SPH_DENSITY_FILTER
#define SPH_OPT_filter_period SPH_FILTER_PERIOD
#define SPH_OPT_kernel_correction SPH_KERNEL_CORRECTION
#define SPH_OPT_viscosity SPH_VISCOSITY
#define SPH_OPT_eos SPH_EOS
#define SPH_OPT_boundary SPH_BOUNDARY
#define SPH_OPT_dbc_period SPH_DBC_PERIOD
#define SPH_OPT_riemann SPH_RIEMANN
#define SPH_OPT_periodic_x SPH_PERIODIC_X
#define SPH_OPT(run, name) ((void)(run), SPH_OPT_##name)
#else
#define SPH_SPECIALISED 0
#define SPH_OPT(run, name) ((run)->opt.name)
#endif

#endif
