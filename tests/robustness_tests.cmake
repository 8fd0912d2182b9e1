# ---- robustness of the readers (issue 10; included by tests/CMakeLists.txt)

# input quoted in messages is made printable (formats/sph_quote.h)
add_executable(test_sph_quote ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/test_sph_quote.c)
target_link_libraries(test_sph_quote PRIVATE sphformats m)
sph_test(test_sph_quote LABEL unit COMMAND test_sph_quote)
sph_test(gen_binary_input LABEL errors
         COMMAND bash ${SCRIPTS}/binary_input.sh $<TARGET_FILE:sphgen>)

# The inputs the fuzzers found (tests/fuzz/regressions/READER/), run through
# the harness's own checks in this build (fuzz_readers.c without libFuzzer):
# under ASan + UBSan in CI's sanitizer build. tests/fuzz/fuzz_tests.cmake
# (-DSPH_FUZZ=ON) has the fuzzers themselves.
add_executable(fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_readers.c)
target_link_libraries(fuzz_replay PRIVATE sphgenlib sphsolver m)
add_executable(make_h5_regressions ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/make_h5_regressions.c)
target_link_libraries(make_h5_regressions PRIVATE HDF5::HDF5)
set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions)
file(GLOB readers RELATIVE ${regressions} ${regressions}/*)
# h5: made at test time (below); hdf5: inputs that crash libhdf5 itself, kept as a record
list(REMOVE_ITEM readers h5 hdf5)
foreach(r IN LISTS readers)
  if(IS_DIRECTORY ${regressions}/${r})
    sph_test(fuzz_regress_${r} LABEL errors
             COMMAND $<TARGET_FILE:fuzz_replay> ${r} ${regressions}/${r})
  endif()
endforeach()
# the HDF5 ones are made at test time (no binary file committed)
sph_test(fuzz_regress_h5 LABEL errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_h5.sh
                 $<TARGET_FILE:make_h5_regressions> $<TARGET_FILE:fuzz_replay> ${regressions}/h5)
