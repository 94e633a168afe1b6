# Batches as Slurm array jobs on a real single-node cluster started by the test.
# Skipped (exit 77), never passed, when Slurm cannot be started here (not root, no packages).
add_test(NAME Slurm.ArrayJobAndMergeEqualTheLocalBatch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh $<TARGET_FILE:octamp> ${OCTAMP_SOURCE_ROOT})
set_tests_properties(Slurm.ArrayJobAndMergeEqualTheLocalBatch PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600
                     RUN_SERIAL TRUE)
