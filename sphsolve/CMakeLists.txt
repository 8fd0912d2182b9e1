add_executable(sphsolve main.c)
target_link_libraries(sphsolve PRIVATE sphformats sphversion)
install(TARGETS sphsolve)
