option(SPH_SINGLE "Build the solver in single precision (float)" OFF)

set(SPH_SOLVER_SOURCES
    params.c
    load.c
    particles.c
    cells.c
    limits.c
    interaction.c
    timestep.c
    boundary/dbc.c
    objects/gate.c
    filter/filter_shepard.c
    filter/filter_mls.c
    integrator/predictor_corrector.c
    energy.c
    output.c
    simulation.c
)

add_library(sphsolver STATIC ${SPH_SOLVER_SOURCES})
target_include_directories(sphsolver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphsolver PUBLIC sphformats sphversion m)
if(SPH_SINGLE)
  target_compile_definitions(sphsolver PUBLIC SPH_SINGLE=1)
endif()

add_executable(sphsolve main.c)
target_link_libraries(sphsolve PRIVATE sphsolver)
install(TARGETS sphsolve)

add_executable(sphcompare sphcompare.c)
target_link_libraries(sphcompare PRIVATE sphformats sphversion m)
install(TARGETS sphcompare)
