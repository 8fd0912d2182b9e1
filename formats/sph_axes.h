/* The physics option axes of SPHysics: one list per axis, the single source
 * of the option values, their names in sph_options.h (sphgen) and in
 * messages and reports (sphsolve), sphsolve's enums, its checks of what it
 * implements and its dispatch switches.
 *
 * A member list is an X-macro taking the macro to apply and one argument
 * passed through to it:
 *   X(arg, NAME, name, value, "text", SOLVER)
 * NAME gives SPH_<AXIS>_<NAME> in sph_options.h and <AXIS>_<NAME> in the
 * solver, name the variant's function suffix, value the INDAT value, text
 * the words of messages, and SOLVER is YES where sphsolve implements the
 * member and NO where it refuses it by name (SPH_AXIS_YES / SPH_AXIS_NO
 * below); D2 where only the 2D solver implements it (the 3D build, compiled
 * with SPH_DIM=3, refuses it by name). Adding a variant to sphsolve is
 * changing its NO to YES (or D2 to YES) here and writing its variant file. */
#ifndef SPH_AXES_H
#define SPH_AXES_H

#define SPH_AXIS_YES 1
#define SPH_AXIS_NO 0
#if defined(SPH_DIM) && SPH_DIM == 3
#define SPH_AXIS_D2 0
#else
#define SPH_AXIS_D2 1
#endif

#define SPH_KERNEL_LIST(X, a)                                                                     \
    X(a, GAUSSIAN, gaussian, 1, "Gaussian", YES)                                                  \
    X(a, QUADRATIC, quadratic, 2, "quadratic", YES)                                               \
    X(a, CUBIC, cubic, 3, "cubic spline", YES)                                                    \
    X(a, WENDLAND, wendland, 5, "Wendland quintic", YES)

#define SPH_INTEGRATOR_LIST(X, a)                                                                 \
    X(a, PREDICTOR_CORRECTOR, predictor_corrector, 1, "predictor-corrector", YES)                 \
    X(a, VERLET, verlet, 2, "Verlet", YES)                                                        \
    X(a, SYMPLECTIC, symplectic, 3, "symplectic", YES)                                             \
    X(a, BEEMAN, beeman, 4, "Beeman", YES)

#define SPH_DENSITY_FILTER_LIST(X, a)                                                             \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, SHEPARD, shepard, 1, "Shepard", YES)                                                     \
    X(a, MLS, mls, 2, "moving least squares", YES)

#define SPH_KERNEL_CORRECTION_LIST(X, a)                                                          \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, KC, kc, 1, "KC (corrected kernel)", YES)                                                  \
    X(a, KGC, kgc, 2, "KGC (corrected kernel gradient)", D2)

#define SPH_VISCOSITY_LIST(X, a)                                                                  \
    X(a, ARTIFICIAL, artificial, 1, "artificial (Monaghan)", YES)                                 \
    X(a, LAMINAR, laminar, 2, "laminar", YES)                                                      \
    X(a, LAMINAR_SPS, laminar_sps, 3, "laminar + sub-particle-scale turbulence", D2)

#define SPH_EOS_LIST(X, a)                                                                        \
    X(a, TAIT, tait, 1, "Tait", YES)                                                              \
    X(a, IDEAL_GAS, ideal_gas, 2, "ideal gas", YES)                                               \
    X(a, MORRIS, morris, 3, "Morris", YES)

#define SPH_BOUNDARY_LIST(X, a)                                                                   \
    X(a, REPULSIVE, repulsive, 1, "repulsive force (Monaghan & Kos)", D2)                         \
    X(a, DYNAMIC, dynamic, 2, "dynamic particles (Dalrymple & Knio)", YES)

#define SPH_RIEMANN_LIST(X, a)                                                                    \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, CONSERVATIVE, conservative, 1, "conservative (Vila)", D2)                               \
    X(a, NONCONSERVATIVE, nonconservative, 2, "non-conservative (Parshikov)", D2)

#define SPH_LIMITER_LIST(X, a)                                                                    \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, BETA_MINMOD, beta_minmod, 1, "beta-minmod", NO)

#define SPH_PRECISION_XZ_LIST(X, a)                                                               \
    X(a, SINGLE, single, 1, "single (float)", YES)                                                \
    X(a, DOUBLE, double, 2, "double", YES)

/* The axes the solver reads from INDAT:
 *   X(AXIS, field, indat_field, "what", LIST)
 * AXIS spells SPH_<AXIS> in sph_options.h, field the member of struct
 * sph_options and of SPH_OPT(run, field), indat_field the member of struct
 * sph_indat (and its key in messages). */
#define SPH_SOLVER_AXES(X)                                                                        \
    X(KERNEL, kernel, i_kernel, "kernel", SPH_KERNEL_LIST)                                        \
    X(INTEGRATOR, integrator, i_algorithm, "time stepping", SPH_INTEGRATOR_LIST)                  \
    X(DENSITY_FILTER, density_filter, i_densityFilter, "density filter", SPH_DENSITY_FILTER_LIST) \
    X(KERNEL_CORRECTION, kernel_correction, i_kernelcorrection, "kernel correction",              \
      SPH_KERNEL_CORRECTION_LIST)                                                                 \
    X(VISCOSITY, viscosity, i_viscos, "viscosity", SPH_VISCOSITY_LIST)                            \
    X(EOS, eos, i_EoS, "equation of state", SPH_EOS_LIST)                                         \
    X(BOUNDARY, boundary, iBC, "boundary condition", SPH_BOUNDARY_LIST)                           \
    X(RIEMANN, riemann, iRiemannSolver, "Riemann solver", SPH_RIEMANN_LIST)

/* The physics beyond the legacy (issue 15): not in INDAT, whose layout is
 * the legacy's, but in PHYSICS, a file of our own beside it
 * (formats/io_physics.h). A case without that file runs the legacy
 * numerics: every axis's value 0 is "none". The file spells a member by its
 * lower-case name (the `name` column). */
#define SPH_DENSITY_DIFFUSION_LIST(X, a)                                                          \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, MOLTENI, molteni, 1, "Molteni & Colagrossi (2009)", YES)                                 \
    X(a, FOURTAKAS, fourtakas, 2, "Fourtakas et al. (2019)", YES)                                 \
    X(a, ANTUONO, antuono, 3, "delta-SPH (Antuono et al. 2010)", YES)

#define SPH_MDBC_LIST(X, a)                                                                       \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, NO_SLIP, no_slip, 1, "mDBC (English et al. 2022), no-slip", YES)                         \
    X(a, FREE_SLIP, free_slip, 2, "mDBC, free-slip (English et al. 2022)", YES)

#define SPH_SHIFTING_LIST(X, a)                                                                   \
    X(a, NONE, none, 0, "none", YES)                                                              \
    X(a, LIND, lind, 1, "particle shifting (Lind et al. 2012)", YES)

/* The axes PHYSICS holds: X(AXIS, field, "key", "what", LIST). AXIS spells
 * SPH_<AXIS> in sph_options.h, field the member of struct sph_physics and
 * of SPH_OPT(run, field), key the file's key. */
#define SPH_PHYSICS_AXES(X)                                                                       \
    X(DENSITY_DIFFUSION, density_diffusion, "density_diffusion", "density diffusion",            \
      SPH_DENSITY_DIFFUSION_LIST)                                                                 \
    X(MDBC, mdbc, "mdbc", "modified dynamic boundaries", SPH_MDBC_LIST)                           \
    X(SHIFTING, shifting, "shifting", "particle shifting", SPH_SHIFTING_LIST)

/* Whether value v is a member of LIST that sphsolve implements: an integer
 * constant expression when v is one (usable in #if and _Static_assert). */
#define SPH_AXIS_HAS_(v, NAME, name, value, text, SOLVER) || ((v) == (value) && SPH_AXIS_##SOLVER)
#define SPH_AXIS_IMPLEMENTS(LIST, v) (0 LIST(SPH_AXIS_HAS_, v))
/* whether v is a member at all */
#define SPH_AXIS_KNOWS_(v, NAME, name, value, text, SOLVER) || ((v) == (value))
#define SPH_AXIS_KNOWN(LIST, v) (0 LIST(SPH_AXIS_KNOWS_, v))

/* A member as data, for tables built from a list:
 *   static const struct sph_axis_member m[] = {LIST(SPH_AXIS_MEMBER, _)}; */
struct sph_axis_member {
    int value;
    const char *name, *text;
    int solver;
};
#define SPH_AXIS_MEMBER(a, NAME, name, value, text, SOLVER)                                       \
    {value, #NAME, text, SPH_AXIS_##SOLVER},

#endif
