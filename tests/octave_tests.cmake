# ---- MATLAB/Octave post-processing (matlab/): read, plot and animate a short
# run headless in GNU Octave. Skips (exit 77, saying why) without octave.
sph_test(octave_postprocessing LABEL octave
         COMMAND bash ${SCRIPTS}/octave.sh $<TARGET_FILE:sphgen> $<TARGET_FILE:sphsolve>
                 ${PROJECT_SOURCE_DIR}/matlab ${SPH_CASES}/Case1/Case1.txt)
set_tests_properties(octave_postprocessing PROPERTIES TIMEOUT 300)
# the floating bodies' history (PART.h5) read and plotted
sph_test(octave_bodies LABEL octave
         COMMAND bash ${SCRIPTS}/octave_bodies.sh $<TARGET_FILE:sphgen> $<TARGET_FILE:sphsolve>
                 ${PROJECT_SOURCE_DIR}/matlab ${SPH_CASES}/Case6/Case6.txt 0.1002)
