# reel_util: the bottom of renderer/, small helpers its folders share: files written whole
# (TemporaryFile), external programs (run_program), CSV cells, one number as text, the median of
# timings, reel's version and the allocator's thresholds (heap_tuning). It needs only the C++
# library.
add_library(reel_util STATIC
    csv_cells.cpp
    format.cpp
    heap_tuning.cpp
    run_program.cpp
    temporary_file.cpp
    version.cpp)
reel_target_defaults(reel_util)
target_compile_definitions(reel_util PRIVATE REEL_VERSION="${PROJECT_VERSION}")
