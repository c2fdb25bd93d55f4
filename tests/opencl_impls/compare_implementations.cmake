# One check of the same kernels on PoCL, Mesa's rusticl (llvmpipe) and Oclgrind (the CMake side
# of tests/opencl_impls; CMakeLists.txt there lists the checks). Run as
#   cmake -DMODE=trees|render|race|rusticl -DREEL=... [-DPROBE=...] [-DPIXELS=tiles|spans]
#         -DOUT=dir "-DARGS=a;b" -P this
# - trees: `reel bvh ARGS --json` on each implementation. Where both sides offer correctly
#   rounded division the trees must be byte-identical; elsewhere (rusticl, Oclgrind) the
#   topology must be and the SAH within 1e-6 of PoCL's. With -DOCLGRIND=1 the Oclgrind build
#   runs under --data-races --check-api, and any line in its log fails the check.
# - render: `reel render ARGS` (a job) under Oclgrind with --data-races --check-api and the
#   pixel mapping PIXELS; any line in its log fails the check.
# - race: PROBE (the deliberately racy kernel) under Oclgrind; its log must report the race.
# - rusticl: runs ARGS (a command) with rusticl's llvmpipe device chosen.
# An implementation that is not installed fails under CI=true and is skipped elsewhere
# (the test's SKIP_REGULAR_EXPRESSION matches "SKIPPED:").

file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(rusticl_env RUSTICL_ENABLE=swrast REEL_DEVICE=)

# Macros, so that their return() ends the script: the check is skipped (or, under CI=true,
# fails) when the implementation it needs is not installed.
macro(skip_without what)
    if("$ENV{CI}" STREQUAL "true")
        message(FATAL_ERROR "${what} is not installed; CI must have it (.ci/install-deps)")
    endif()
    message("SKIPPED: ${what} is not installed")
    return()
endmacro()

macro(need_rusticl)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env ${rusticl_env} ${REEL} devices
                            --platform rusticl
                    RESULT_VARIABLE rusticl_rc OUTPUT_QUIET ERROR_QUIET)
    if(NOT rusticl_rc EQUAL 0)
        skip_without("rusticl's llvmpipe device (mesa-opencl-icd)")
    endif()
endmacro()

macro(need_oclgrind)
    find_program(oclgrind_exe oclgrind)
    if(NOT oclgrind_exe)
        skip_without("oclgrind")
    endif()
endmacro()

# Oclgrind's log must be empty: it has no fail-on-report option, and exits with reel's status.
function(expect_clean_log log)
    file(READ "${log}" text)
    if(NOT text STREQUAL "")
        message(FATAL_ERROR "Oclgrind reported problems (${log}):\n${text}")
    endif()
endfunction()

# Runs `reel bvh ARGS EXTRA --json` behind the PREFIX command (an environment, the oclgrind
# wrapper) and reads the JSON into <out>_*.
function(build_tree out)
    cmake_parse_arguments(B "" "" "PREFIX;EXTRA" ${ARGN})
    execute_process(COMMAND ${B_PREFIX} ${REEL} bvh ${ARGS} ${B_EXTRA} --json --repeat 1
                    RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "reel bvh ${ARGS} (${out}) failed (${rc}): ${err}")
    endif()
    file(WRITE "${OUT}/${out}.json" "${json}")
    foreach(key device sah_cost bytes_hash topology_hash correctly_rounded_divide valid)
        string(JSON value GET "${json}" ${key})
        set(${out}_${key} "${value}" PARENT_SCOPE)
    endforeach()
endfunction()

function(expect_same_tree ref other)
    if(NOT ${other}_valid)
        message(FATAL_ERROR "${other}: the tree is invalid (${OUT}/${other}.json)")
    endif()
    if(${ref}_correctly_rounded_divide AND ${other}_correctly_rounded_divide)
        if(NOT ${ref}_bytes_hash STREQUAL ${other}_bytes_hash)
            message(FATAL_ERROR "${other} (${${other}_device}) built other bytes than ${ref}: "
                                "${${other}_bytes_hash} vs ${${ref}_bytes_hash}")
        endif()
        message("${other}: byte-identical to ${ref} (${${other}_bytes_hash})")
        return()
    endif()
    if(NOT ${ref}_topology_hash STREQUAL ${other}_topology_hash)
        message(FATAL_ERROR "${other} (${${other}_device}) built another topology than ${ref}: "
                            "${${other}_topology_hash} vs ${${ref}_topology_hash}")
    endif()
    # |a - b| <= 1e-6 * a, in CMake's integer-free arithmetic: math(EXPR) has no floats.
    set(a ${${ref}_sah_cost})
    set(b ${${other}_sah_cost})
    execute_process(COMMAND awk "BEGIN { d = ${a} - ${b}; if (d < 0) d = -d; exit !(d <= 1e-6 * ${a}) }"
                    RESULT_VARIABLE far)
    if(NOT far EQUAL 0)
        message(FATAL_ERROR "${other}: SAH ${b} is not within 1e-6 of ${ref}'s ${a}")
    endif()
    set(bytes "other box bits")
    if(${ref}_bytes_hash STREQUAL ${other}_bytes_hash)
        set(bytes "the same bytes too")
    endif()
    message("${other}: same topology as ${ref}, SAH ${b} vs ${a}, ${bytes} "
            "(division not correctly rounded, so bytes are not required)")
endfunction()

if(MODE STREQUAL "trees")
    need_rusticl()
    build_tree(pocl PREFIX ${CMAKE_COMMAND} -E env REEL_DEVICE= EXTRA --platform pocl)
    build_tree(rusticl PREFIX ${CMAKE_COMMAND} -E env ${rusticl_env} EXTRA --platform rusticl)
    expect_same_tree(pocl rusticl)
    if(OCLGRIND)
        need_oclgrind()
        build_tree(oclgrind PREFIX ${oclgrind_exe} --data-races --check-api --log
                                   "${OUT}/oclgrind.log")
        expect_clean_log("${OUT}/oclgrind.log")
        expect_same_tree(pocl oclgrind)
    endif()
elseif(MODE STREQUAL "render")
    need_oclgrind()
    # -O0: Oclgrind 21.10 cannot run the Whitted kernel as its optimizer leaves it
    # (llvm.experimental.noalias.scope.decl) and its --uninitialized check crashes on the
    # builder's; and at -O0 no function may be forced inline (kernels/shared/cl_compat.h,
    # kernels/NOTES.md).
    execute_process(COMMAND ${CMAKE_COMMAND} -E env
                            "OCLGRIND_BUILD_OPTIONS=-O0 -D REEL_NO_FORCED_INLINE"
                            REEL_PIXEL_MAPPING=${PIXELS} REEL_DEVICE=
                            ${oclgrind_exe} --data-races --check-api --log "${OUT}/oclgrind.log"
                            ${REEL} render ${ARGS} --set output.dir=${OUT}/frames --overwrite
                            --quiet
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "reel render ${ARGS} under Oclgrind failed (${rc}): ${out}${err}")
    endif()
    expect_clean_log("${OUT}/oclgrind.log")
    message("${ARGS} (${PIXELS}): no Oclgrind report")
elseif(MODE STREQUAL "race")
    need_oclgrind()
    execute_process(COMMAND ${oclgrind_exe} --data-races --check-api --log "${OUT}/oclgrind.log"
                            ${PROBE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "the race probe failed to run (${rc}): ${out}${err}")
    endif()
    file(READ "${OUT}/oclgrind.log" text)
    if(NOT text MATCHES "data race")
        message(FATAL_ERROR "Oclgrind did not report the race probe's data race; log:\n${text}")
    endif()
    message("Oclgrind reported the deliberate race, as it must")
elseif(MODE STREQUAL "rusticl")
    need_rusticl()
    execute_process(COMMAND ${CMAKE_COMMAND} -E env RUSTICL_ENABLE=swrast REEL_DEVICE=rusticl
                            REEL_GOLDEN_OUT=${OUT} ${ARGS} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "on rusticl: ${ARGS} failed (${rc})")
    endif()
else()
    message(FATAL_ERROR "MODE must be trees, render, race or rusticl, not '${MODE}'")
endif()
