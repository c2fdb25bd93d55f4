# configs/farm/ under a real scheduler: slurm_array_test.sh starts a single-node Slurm (munged,
# slurmctld, slurmd) in a scratch folder of the build tree, renders a job as a 4-task array
# with configs/farm/slurm-array.sh, requeues one task mid-render, and compares the frames and
# the merged stats.csv with a one-process render. It needs root and the Debian packages
# slurm-wlm and munge, and skips (exit 77, with the reason) where the daemons cannot start.
# About 40 s of two cores (30-43 s measured on the shared development machine): e2e, so the
# sanitizer pass leaves it out, and RUN_SERIAL, so that ctest -j does not starve the requeue's
# timing or double its wall time. Under CI=true a skip is a failure (slurm_array_test.sh).
add_test(NAME slurm.array_requeued_task_equals_one_process
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:reel>
        ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.array_requeued_task_equals_one_process PROPERTIES
    LABELS "slurm;e2e" SKIP_RETURN_CODE 77 TIMEOUT 150 RUN_SERIAL TRUE)
