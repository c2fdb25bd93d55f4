# cmake -DROOT=<source tree> -P check_layers.cmake
#
# Fails, listing every offending line, when a file of kernels/, bvh/, sequences/ or renderer/
# includes a project file from a layer above its own. The layers, from the bottom (README.md,
# "Layout"):
#   kernels/shared   structs and scalar helpers both host C++ and OpenCL C include
#   kernels/*        device sources (build/, trace/, rig/, test/)      -> kernels/shared
#   kernels/host     the host-side OpenCL runtime and the error types -> kernels/shared
#   bvh/, sequences/ (neither includes the other)                     -> kernels/shared, kernels/host
#   renderer/        the tracer host side, job/, batch/                -> the above
#   renderer/bench   `reel bench`                                      -> renderer/ and below
#   renderer/cli     the `reel` executable                             -> everything
# A quoted include is a project path when it starts with a top-level folder, and otherwise
# relative to the including file (as the kernel loader resolves it, with kernels/ as fallback).
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
    message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layers.cmake")
endif()

function(layer_of path out)
    if(path MATCHES "^kernels/shared/")
        set(layer kernels/shared)
    elseif(path MATCHES "^kernels/host/")
        set(layer kernels/host)
    elseif(path MATCHES "^kernels/")
        set(layer kernels/device)
    elseif(path MATCHES "^(bvh|sequences)/")
        set(layer ${CMAKE_MATCH_1})
    elseif(path MATCHES "^renderer/(bench|cli)/")
        set(layer renderer/${CMAKE_MATCH_1})
    elseif(path MATCHES "^renderer/")
        set(layer renderer)
    else()
        set(layer "")  # tests/ and anything else outside the product's layers
    endif()
    set(${out} "${layer}" PARENT_SCOPE)
endfunction()

set(below_kernels/device kernels/shared)
set(below_kernels/host kernels/shared)
set(below_bvh kernels/shared kernels/host)
set(below_sequences kernels/shared kernels/host)
set(below_renderer kernels/shared kernels/host bvh sequences)
set(below_renderer/bench ${below_renderer} renderer)
set(below_renderer/cli ${below_renderer/bench} renderer/bench)

file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/kernels/*.h ${ROOT}/kernels/*.cpp ${ROOT}/kernels/*.cl
     ${ROOT}/bvh/*.h ${ROOT}/bvh/*.cpp
     ${ROOT}/sequences/*.h ${ROOT}/sequences/*.cpp
     ${ROOT}/renderer/*.h ${ROOT}/renderer/*.cpp)
list(SORT sources)

set(problems "")
set(checked 0)
foreach(file IN LISTS sources)
    layer_of(${file} from)
    get_filename_component(dir ${file} DIRECTORY)
    file(STRINGS ${ROOT}/${file} lines)
    set(line_no 0)
    foreach(line IN LISTS lines)
        math(EXPR line_no "${line_no} + 1")
        if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
            continue()
        endif()
        set(target ${CMAKE_MATCH_1})
        math(EXPR checked "${checked} + 1")
        if(target MATCHES "^(kernels|bvh|sequences|renderer|tests)/")
            set(included ${target})
        else()
            cmake_path(SET included NORMALIZE "${dir}/${target}")
            if(NOT EXISTS ${ROOT}/${included} AND EXISTS ${ROOT}/kernels/${target})
                cmake_path(SET included NORMALIZE "kernels/${target}")
            endif()
            if(NOT EXISTS ${ROOT}/${included})
                continue()  # not a project file (a quoted third-party header)
            endif()
        endif()
        layer_of(${included} to)
        if(to STREQUAL from OR to IN_LIST below_${from})
            continue()
        endif()
        if(to STREQUAL "")
            set(to "outside the product's layers")
        endif()
        list(APPEND problems "${file}:${line_no}: includes ${included} (${to}), above ${from}")
    endforeach()
endforeach()

list(LENGTH sources file_count)
if(problems)
    list(LENGTH problems count)
    list(JOIN problems "\n" text)
    message(NOTICE "${count} include(s) point up a layer:\n${text}")
    message(FATAL_ERROR "layers: ${count} of ${checked} includes point up")
endif()
message(STATUS "layers: ${checked} includes in ${file_count} files point down or sideways")
