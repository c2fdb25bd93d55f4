find_package(GTest REQUIRED)
include(GoogleTest)

# Test data lives beside the repository (../shared/data), never copied into it. Without it
# the test targets are left out, said once here, so that `make demo` (procedural, no assets)
# works in any clone; `make test` refuses then (Makefile).
set(REEL_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
if(NOT IS_DIRECTORY "${REEL_SHARED_DATA_DIR}")
    message(STATUS "reel: no tests: they read their assets from ${REEL_SHARED_DATA_DIR}, which "
                   "does not exist (clone reel beside shared/ to build them)")
    return()
endif()

# reel_add_test_binary(name sources... LIBS libs...): one GoogleTest binary per folder,
# each test discovered as its own CTest entry. DISCOVERY_MODE PRE_TEST so building does not
# run the binaries (which would start PoCL at build time).
function(reel_add_test_binary name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    reel_target_defaults(${name})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        REEL_SHARED_DATA_DIR="${REEL_SHARED_DATA_DIR}"
        REEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
        PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# The CMake-level checks of the `reel` executable (exit code, one-line error) share one script.
set(REEL_EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_failure.cmake)

# reel_add_failure_test(name [COMMAND exe] ARGS a,b,... [ENV NAME=value] EXIT code STDERR regex
# [ONE_LINE]): runs `exe` (default: reel) through that script, which checks the exit code, that
# stderr matches the regex and, with ONE_LINE, that it is a single line. One function instead
# of spelling the script's -D variables out in every such test.
function(reel_add_failure_test name)
    cmake_parse_arguments(ARG "ONE_LINE" "COMMAND;ARGS;ENV;EXIT;STDERR" "" ${ARGN})
    if(NOT ARG_COMMAND)
        set(ARG_COMMAND $<TARGET_FILE:reel>)
    endif()
    set(optional)
    if(DEFINED ARG_ENV)
        list(APPEND optional -DENV=${ARG_ENV})
    endif()
    if(ARG_ONE_LINE)
        list(APPEND optional -DEXPECT_ONE_LINE=1)
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCOMMAND=${ARG_COMMAND} "-DARGS=${ARG_ARGS}"
        -DEXPECT_EXIT=${ARG_EXIT} "-DEXPECT_STDERR=${ARG_STDERR}" ${optional}
        -P ${REEL_EXPECT_FAILURE})
endfunction()

# The folders mirror the source tree (tests/bvh <-> bvh/, tests/renderer/job <-> renderer/job/,
# ...); each builds one binary labelled after its folder. golden/, hard_cases/ and fuzz/ test
# the product across layers; support/ holds the helpers the folders share. configs/farm/
# (<-> configs/farm/) builds no binary: a script runs slurm-array.sh under a real single-node
# Slurm (label slurm). The label `e2e` marks the slow end-to-end tests (committed golden
# images, farms of `reel` processes, the Slurm cluster, benchmark runs) that the sanitizer
# pass skips (.ci/sanitize). It is set per folder (the LABELS directory property), since
# gtest_discover_tests in CMake 3.25 passes one label only.
add_subdirectory(support)
add_subdirectory(kernels)
add_subdirectory(kernels/host)
add_subdirectory(bvh)
add_subdirectory(sequences)
add_subdirectory(renderer)
add_subdirectory(renderer/util)
add_subdirectory(renderer/plot)
add_subdirectory(renderer/job)
add_subdirectory(renderer/batch)
add_subdirectory(renderer/compare)
add_subdirectory(renderer/golden)
add_subdirectory(renderer/preview)
add_subdirectory(renderer/cli)
add_subdirectory(renderer/cli/processes)
add_subdirectory(renderer/bench)
add_subdirectory(golden)
add_subdirectory(opencl_impls)
add_subdirectory(hard_cases)
add_subdirectory(fuzz)
add_subdirectory(configs/farm)

# Includes point down the layers (support/check_layers.cmake says which). The second test runs
# the check over a small tree written here, whose files each include one layer too high, lie in
# the renderer/ root, or reach OpenCL from a folder that holds none, and expects every one of
# them named.
add_test(NAME layers.includes_point_down COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.cmake)
set(layer_fixture ${CMAKE_CURRENT_BINARY_DIR}/layer_fixture)
file(REMOVE_RECURSE ${layer_fixture})
file(WRITE ${layer_fixture}/bvh/builder.h "#include \"renderer/trace/tracer.h\"\n")
file(WRITE ${layer_fixture}/sequences/mesh.cpp "#include \"bvh/builder.h\"\n")
file(WRITE ${layer_fixture}/kernels/shared/node.h "#include \"../host/context.h\"\n")
file(WRITE ${layer_fixture}/kernels/host/context.h "#include \"kernels/shared/node.h\"\n")
file(WRITE ${layer_fixture}/kernels/host/queue.h "#include <CL/opencl.hpp>\n")
file(WRITE ${layer_fixture}/renderer/bench/trace.cpp "#include \"renderer/cli/main.h\"\n")
file(WRITE ${layer_fixture}/renderer/trace/tracer.h "#include \"renderer/bench/trace.h\"\n")
file(WRITE ${layer_fixture}/renderer/trace/gpu.h "#include \"kernels/host/queue.h\"\n")
file(WRITE ${layer_fixture}/renderer/util/format.h "#include \"renderer/trace/tracer.h\"\n")
file(WRITE ${layer_fixture}/renderer/plot/plot.cpp "#include \"renderer/job/job.h\"\n")
file(WRITE ${layer_fixture}/renderer/batch/frame_loop.cpp "#include \"renderer/trace/gpu.h\"\n")
file(WRITE ${layer_fixture}/renderer/tracer.cpp "\n")
reel_add_failure_test(layers.an_upward_include_is_named
    COMMAND ${CMAKE_COMMAND}
    ARGS "-DROOT=${layer_fixture},-P,${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.cmake"
    EXIT 1 STDERR "7 include.s. point up a layer:.*bvh/builder.h:1: includes renderer/trace/tracer.h .renderer/trace., above bvh.*kernels/shared/node.h:1: includes kernels/host/context.h.*renderer/bench/trace.cpp:1: includes renderer/cli/main.h.*renderer/plot/plot.cpp:1: includes renderer/job/job.h .renderer/job., above renderer/plot.*renderer/trace/tracer.h:1: includes renderer/bench/trace.h .renderer/bench., above renderer/trace.*renderer/util/format.h:1: includes renderer/trace/tracer.h .renderer/trace., above renderer/util.*sequences/mesh.cpp:1: includes bvh/builder.h.*1 source file.s. in the renderer/ root, which holds only folders:.renderer/tracer.cpp.*1 file.s. reach OpenCL:.renderer/batch/frame_loop.cpp: reaches OpenCL .renderer/batch holds none.: renderer/batch/frame_loop.cpp -> renderer/trace/gpu.h -> kernels/host/queue.h -> <CL/opencl.hpp>")
set_tests_properties(layers.includes_point_down layers.an_upward_include_is_named PROPERTIES
    LABELS layers)
