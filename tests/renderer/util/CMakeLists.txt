# Files written whole under a temporary name (the rename, removal when not committed, scratch
# folders) and the child processes that gnuplot and ffmpeg run as (PATH lookup, the
# missing-program error, captured output), and the allocator's thresholds.
reel_add_test_binary(reel_util_tests
    SOURCES heap_tuning_test.cpp run_program_test.cpp temporary_file_test.cpp
    LIBS reel_util
    LABELS util)
