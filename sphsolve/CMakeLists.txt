option(SPH_SINGLE "Build sphsolve in single precision (float)" OFF)
option(SPH_LEGACY_EXACT "Build sphsolve in the legacy-exact mode (float, the legacy operation order)" OFF)
option(SPH_POSITIONS_DOUBLE "Legacy-exact mode: positions in double (cases generated with XYZ precision 2)" OFF)
set(SPH_OPTIONS_HEADER "" CACHE FILEPATH
    "sph_options.h of a case: build sphsolve specialised to its options (compile-time constants)")

set(SPH_SOLVER_SOURCES
    options.c
    params.c
    load.c
    capacity.c
    particles.c
    shares.c
    cells.c
    limits.c
    interaction.c
    timestep.c
    boundary/dbc.c
    boundary/mdbc.c
    boundary/normals.c
    viscosity/sps_stress.c
    diffusion/density_diffusion.c
    diffusion/density_gradient.c
    shifting/shifting.c
    objects/objects.c
    objects/gate.c
    objects/paddle.c
    objects/wedge.c
    objects/body.c
    riemann/riemann_sweep.c
    filter/filter_shepard.c
    filter/filter_mls.c
    vorticity/vorticity.c
    kernel_correction/kernel_correction_kc.c
    kernel_correction/kernel_correction_kgc.c
    integrator/stages.c
    integrator/predictor_corrector.c
    integrator/symplectic.c
    integrator/verlet.c
    integrator/beeman.c
    integrator/conservative.c
    energy.c
    output.c
    resume.c
    report.c
    simulation.c
)

find_package(OpenMP COMPONENTS C)

# One physics source, built as a library per arithmetic mode.
function(sph_solver_library name)
  cmake_parse_arguments(S "" "" "DEFINITIONS" ${ARGN})
  add_library(${name} STATIC ${SPH_SOLVER_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC sphformats sphformats_h5 sphversion m)
  if(OpenMP_C_FOUND)
    target_link_libraries(${name} PUBLIC OpenMP::OpenMP_C)
  endif()
  target_compile_definitions(${name} PUBLIC ${S_DEFINITIONS})
endfunction()

set(main_defs "")
if(SPH_LEGACY_EXACT)
  list(APPEND main_defs SPH_SINGLE=1 SPH_LEGACY_EXACT=1)
  if(SPH_POSITIONS_DOUBLE)
    list(APPEND main_defs SPH_POS_DOUBLE=1)
  endif()
elseif(SPH_SINGLE)
  list(APPEND main_defs SPH_SINGLE=1)
endif()
if(SPH_OPTIONS_HEADER)
  get_filename_component(SPH_OPTIONS_HEADER "${SPH_OPTIONS_HEADER}" ABSOLUTE)
  if(NOT EXISTS "${SPH_OPTIONS_HEADER}")
    message(FATAL_ERROR "SPH_OPTIONS_HEADER: ${SPH_OPTIONS_HEADER} does not exist")
  endif()
  list(APPEND main_defs "SPH_OPTIONS_HEADER=\"${SPH_OPTIONS_HEADER}\"")
  # a 3D case's header (SPH_CASE_DIM 3) specialises a 3D sphsolve
  file(STRINGS "${SPH_OPTIONS_HEADER}" case_dim REGEX "^#define SPH_CASE_DIM 3")
  if(case_dim)
    list(APPEND main_defs SPH_DIM=3)
  endif()
  message(STATUS "sphsolve specialised to ${SPH_OPTIONS_HEADER}")
endif()
sph_solver_library(sphsolver DEFINITIONS ${main_defs})
add_executable(sphsolve main.c)
target_link_libraries(sphsolve PRIVATE sphsolver)

# The 3D solver: the same sources with SPH_DIM=3 (sph_dim.h); sphsolve
# hands a 3D case to it (main.c).
sph_solver_library(sphsolver3d DEFINITIONS SPH_DIM=3)
add_executable(sphsolve-3d main.c)
target_link_libraries(sphsolve-3d PRIVATE sphsolver3d)

# The legacy-exact solver is always built too: float arithmetic in the
# legacy's operation order, positions in float (XYZ precision 1, as the
# demo dam breaks ask). It reproduces the Fortran's files byte for byte.
# Two engines, positions in float (XYZ precision 1) and in double
# (precision 2), and sphsolve-legacy, which runs the one the case asks for
# (legacy_launcher.c).
include(GNUInstallDirs)
sph_solver_library(sphsolver_legacy DEFINITIONS SPH_SINGLE=1 SPH_LEGACY_EXACT=1)
add_executable(sphsolve-legacy-xz1 main.c)
target_link_libraries(sphsolve-legacy-xz1 PRIVATE sphsolver_legacy)
sph_solver_library(sphsolver_legacy_xz2 DEFINITIONS SPH_SINGLE=1 SPH_LEGACY_EXACT=1 SPH_POS_DOUBLE=1)
add_executable(sphsolve-legacy-xz2 main.c)
target_link_libraries(sphsolve-legacy-xz2 PRIVATE sphsolver_legacy_xz2)
add_executable(sphsolve-legacy legacy_launcher.c)
target_include_directories(sphsolve-legacy PRIVATE ${PROJECT_SOURCE_DIR}/formats)
file(RELATIVE_PATH libexec_rel ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/sphysics-c)
target_compile_definitions(sphsolve-legacy PRIVATE "SPH_LIBEXEC_DIR=\"${libexec_rel}\"")
add_dependencies(sphsolve-legacy sphsolve-legacy-xz1 sphsolve-legacy-xz2)
install(TARGETS sphsolve sphsolve-3d sphsolve-legacy)
install(TARGETS sphsolve-legacy-xz1 sphsolve-legacy-xz2 DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/sphysics-c)

# For the tests: solvers specialised to our Case1, Case2 and Case3 (their headers
# written by sphgen at build time), and the default mode in single
# precision, whichever of the two the main build is not.
if(BUILD_TESTING)
  foreach(c 1 2 3)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/case${c}_options)
    add_custom_command(OUTPUT ${dir}/sph_options.h
                       COMMAND sphgen -q -o ${dir} ${PROJECT_SOURCE_DIR}/cases/Case${c}/Case${c}.txt
                       DEPENDS sphgen ${PROJECT_SOURCE_DIR}/cases/Case${c}/Case${c}.txt
                       COMMENT "sph_options.h of Case${c}, for the specialised test solver")
    add_custom_target(case${c}_options DEPENDS ${dir}/sph_options.h)
    sph_solver_library(sphsolver_case${c} DEFINITIONS "SPH_OPTIONS_HEADER=\"${dir}/sph_options.h\"")
    add_dependencies(sphsolver_case${c} case${c}_options)
    add_executable(sphsolve-case${c} main.c)
    target_link_libraries(sphsolve-case${c} PRIVATE sphsolver_case${c})
  endforeach()
  if(SPH_SINGLE OR SPH_LEGACY_EXACT)
    sph_solver_library(sphsolver_other)
  else()
    sph_solver_library(sphsolver_other DEFINITIONS SPH_SINGLE=1)
  endif()
  add_executable(sphsolve-other main.c)
  target_link_libraries(sphsolve-other PRIVATE sphsolver_other)
endif()

add_executable(sphcompare sphcompare.c)
target_link_libraries(sphcompare PRIVATE sphformats sphversion m)
install(TARGETS sphcompare)

add_executable(sphconvert sphconvert.c)
target_link_libraries(sphconvert PRIVATE sphformats_h5 sphversion)
install(TARGETS sphconvert)

# sphrun: generate, build specialised (cached), run
set(SPHGEN $<TARGET_FILE:sphgen>)
set(SPHSOLVE $<TARGET_FILE:sphsolve>)
configure_file(sphrun.in ${CMAKE_CURRENT_BINARY_DIR}/sphrun.configured @ONLY)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/sphrun INPUT ${CMAKE_CURRENT_BINARY_DIR}/sphrun.configured
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                      WORLD_EXECUTE)

# tools that are not the solver (they link formats/ only)
add_subdirectory(tools)
