# HDF5 run files, XDMF, VTK (issue 6)
add_executable(check_h5 check_h5.c)
target_link_libraries(check_h5 PRIVATE sphformats HDF5::HDF5)
set(legacy_run "")
if(SPH_HAVE_LEGACY)
  set(legacy_run ${SPH_LEGACY_DIR}/runs/Case1)
endif()
sph_test(hdf5_Case1 LABEL format
         COMMAND bash ${SCRIPTS}/hdf5.sh $<TARGET_FILE:sphgen> $<TARGET_FILE:sphsolve>
                 $<TARGET_FILE:sphconvert> $<TARGET_FILE:check_h5> ${SPH_CASES}/Case1/Case1.txt 0.1
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/xdmf3_subset.dtd ${legacy_run})
# what users do first: open the run in ParaView (skipped without pvpython)
sph_test(paraview_Case1 LABEL format
         COMMAND bash ${SCRIPTS}/paraview.sh $<TARGET_FILE:sphgen> $<TARGET_FILE:sphsolve>
                 $<TARGET_FILE:sphconvert> ${SPH_CASES}/Case1/Case1.txt 0.1)
