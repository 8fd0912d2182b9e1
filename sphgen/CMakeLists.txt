add_library(sphgenlib STATIC
    case.c
    case_legacy.c
    case_print.c
    gen_particles.c
    gen_derive.c
    gen_container.c
    gen_wall.c
    gen_obstacle.c
    gen_gate.c
    gen_fill.c
    gen_normals.c
    gen_run.c
    gen_output.c
    options_header.c
)
target_include_directories(sphgenlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphgenlib PUBLIC sphformats sphversion)

add_executable(sphgen main.c)
target_link_libraries(sphgen PRIVATE sphgenlib)
install(TARGETS sphgen)
