# Batch rendering: shard selection, merging shard CSVs, progress lines, interruption, and a
# local simulation of a render farm that runs the `reel` binary as separate processes (so the
# binary must be built first; REEL_BINARY names it).
reel_add_test_binary(reel_batch_tests
    SOURCES
        farm_test.cpp
        frame_loop_batch_test.cpp
        interrupt_test.cpp
        progress_test.cpp
        shard_test.cpp
        stats_merge_test.cpp
    LIBS reel_renderer OpenImageIO::OpenImageIO
    LABELS batch)
target_compile_definitions(reel_batch_tests PRIVATE REEL_BINARY="$<TARGET_FILE:reel>")
add_dependencies(reel_batch_tests reel)

# configs/farm/slurm-array.sh under a fake Slurm environment, with `echo` as reel: task 2 of a
# 0-3 array renders shard 2/4 with --resume and passes extra arguments on; a non-0-based array
# is refused.
set(slurm_script ${PROJECT_SOURCE_DIR}/configs/farm/slurm-array.sh)
add_test(NAME batch.slurm_array_task_is_its_shard COMMAND ${CMAKE_COMMAND} -E env
    REEL=echo SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=3
    SLURM_ARRAY_TASK_COUNT=4 bash ${slurm_script} shot.yaml --set image.spp=16)
set_tests_properties(batch.slurm_array_task_is_its_shard PROPERTIES
    PASS_REGULAR_EXPRESSION "^render shot.yaml --shard 2/4 --resume --set image.spp=16\n$")
add_test(NAME batch.slurm_array_must_start_at_0 COMMAND ${CMAKE_COMMAND} -E env
    REEL=echo SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=4
    bash ${slurm_script} shot.yaml)
set_tests_properties(batch.slurm_array_must_start_at_0 PROPERTIES WILL_FAIL TRUE)

# Every example job in configs/ is valid and its scene opens (a dry run renders nothing).
file(GLOB example_jobs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml)
foreach(job IN LISTS example_jobs)
    get_filename_component(name ${job} NAME_WE)
    add_test(NAME batch.example_job_${name} COMMAND reel render ${job} --dry-run)
    set_tests_properties(batch.example_job_${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "# [0-9]+ frames: ")
    list(APPEND batch_cli_tests batch.example_job_${name})
endforeach()

# reel stats merge from the outside: a one-line error and exit code 1.
add_test(NAME batch.cli_merge_without_shards_is_one_line COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=stats,merge,${CMAKE_CURRENT_BINARY_DIR}"
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: .*no shard statistics files" -DEXPECT_ONE_LINE=1
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
add_test(NAME batch.cli_bad_shard_is_one_line COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel>
    "-DARGS=render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--shard,4/4,--dry-run"
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: --shard: the shard index is 0-based"
    -DEXPECT_ONE_LINE=1 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
add_test(NAME batch.cli_dry_run_lists_the_shard COMMAND reel render
    ${PROJECT_SOURCE_DIR}/configs/demo.yaml --dry-run --shard 1/4 --shard-mode blocks)
set_tests_properties(batch.cli_dry_run_lists_the_shard PROPERTIES PASS_REGULAR_EXPRESSION
    "# shard 1 of 4 \\(blocks\\) of 48 frames; statistics in stats.shard-1-of-4.csv\n# 12 frames: 12, 13, ")
set_tests_properties(batch.slurm_array_task_is_its_shard batch.slurm_array_must_start_at_0
    batch.cli_merge_without_shards_is_one_line batch.cli_bad_shard_is_one_line
    batch.cli_dry_run_lists_the_shard ${batch_cli_tests} PROPERTIES LABELS batch)
