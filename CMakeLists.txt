cmake_minimum_required(VERSION 3.25)
project(reel VERSION 0.1.0 LANGUAGES CXX)

# reel: per frame, a from-scratch binned-SAH BVH on an OpenCL device, Whitted shading there,
# one EXR and one CSV row per frame. See README.md for the layout and ../shared/DESIGN.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(REEL_WERROR "Treat warnings in reel's own targets as errors (CI turns this on)" OFF)
option(REEL_WITH_EMBREE "Build the Embree reference builder (benchmark baseline)" ON)
option(REEL_BUILD_TESTS "Build the GoogleTest suites" ON)

# Warnings and floating-point rules for reel's own targets only. -ffp-contract=off keeps the
# host's float arithmetic bit-identical to the kernels', which are built with FP_CONTRACT OFF,
# so the binned-cpu builder and the device builder can be compared byte for byte.
# REEL_SANITIZE (address,undefined; ON means both) instruments reel's own targets, not the
# libraries they link; undefined behaviour then aborts instead of printing and going on.
# .ci/sanitize uses it in its own build directory. REEL_FUZZ adds libFuzzer's coverage
# instrumentation and the fuzzer targets of tests/fuzz (clang only; .ci/fuzz).
set(REEL_SANITIZE "" CACHE STRING
    "Sanitizers for reel's own targets: address,undefined (ON = both); empty for none")
option(REEL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang, separate build dir)" OFF)
function(reel_target_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
    if(REEL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(REEL_SANITIZE)
        set(sanitizers "${REEL_SANITIZE}")
        if(sanitizers MATCHES "^(ON|on|TRUE|true|YES|yes|1)$")
            set(sanitizers "address,undefined")
        endif()
        target_compile_options(${target} PRIVATE -fsanitize=${sanitizers}
            -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
        target_link_options(${target} PRIVATE -fsanitize=${sanitizers})
    endif()
    if(REEL_FUZZ)
        target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

find_package(OpenCL REQUIRED)
find_package(Threads REQUIRED)
if(REEL_WITH_EMBREE)
    find_package(embree 3 REQUIRED)
endif()

add_subdirectory(kernels)
add_subdirectory(bvh)
add_subdirectory(sequences)
add_subdirectory(renderer)

if(REEL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
