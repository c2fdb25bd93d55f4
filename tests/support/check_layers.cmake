# cmake -DROOT=<source tree> -P check_layers.cmake
#
# Fails, listing every offending line, when a file of kernels/, bvh/, sequences/ or renderer/
# includes a project file from a layer above its own. The layers, from the bottom (README.md,
# "Layout", and renderer/README.md for renderer's folders):
#   kernels/shared     structs and scalar helpers both host C++ and OpenCL C include
#   kernels/*          device sources (build/, trace/, rig/, test/)      -> kernels/shared
#   kernels/host       the host-side OpenCL runtime and the error types -> kernels/shared
#   bvh/, sequences/   (neither includes the other)                     -> kernels/shared, kernels/host
#   renderer/util      small shared helpers                             -> the above
#   renderer/trace     a frame's device work                            -> renderer/util and below
#   renderer/plot      CSV tables and plots                             -> renderer/util and below
#   renderer/job       job files, `reel info`                           -> renderer/trace and below
#   renderer/batch     the frame loop and what it writes                -> renderer/job and below
#   renderer/compare   two renders compared                             -> renderer/job and below
#   renderer/golden    golden record and check                          -> batch, compare and below
#   renderer/preview   movies, contact sheets, stats plots              -> batch, plot and below
#   renderer/bench     `reel bench`                                     -> all of renderer/ but cli
#   renderer/cli       the `reel` executable                            -> everything
# The renderer/ root holds only its folders: a source file there is named too.
#
# It also fails when a file of renderer/util, plot, job, batch, compare, golden or preview
# reaches OpenCL (kernels/host/opencl.h or a <CL/...> header) through any chain of project
# includes: only trace/, bench/ and cli/ compile against the OpenCL context
# (renderer/trace/frame_renderer.h is the OpenCL-free face of a frame's device work).
#
# A quoted include is a project path when it starts with a top-level folder, and otherwise
# relative to the including file (as the kernel loader resolves it, with kernels/ as fallback).
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
    message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layers.cmake")
endif()

set(renderer_folders util trace plot job batch compare golden preview bench cli)

function(layer_of path out)
    if(path MATCHES "^kernels/shared/")
        set(layer kernels/shared)
    elseif(path MATCHES "^kernels/host/")
        set(layer kernels/host)
    elseif(path MATCHES "^kernels/")
        set(layer kernels/device)
    elseif(path MATCHES "^(bvh|sequences)/")
        set(layer ${CMAKE_MATCH_1})
    elseif(path MATCHES "^renderer/([a-z_]+)/" AND CMAKE_MATCH_1 IN_LIST renderer_folders)
        set(layer renderer/${CMAKE_MATCH_1})
    elseif(path MATCHES "^renderer/")
        set(layer renderer)  # the root, or a folder no rule names: nothing may include it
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
set(below_renderer/util ${below_renderer})
set(below_renderer/trace ${below_renderer/util} renderer/util)
set(below_renderer/plot ${below_renderer/util} renderer/util)
set(below_renderer/job ${below_renderer/trace} renderer/trace)
set(below_renderer/batch ${below_renderer/job} renderer/job)
set(below_renderer/compare ${below_renderer/job} renderer/job)
set(below_renderer/golden ${below_renderer/batch} renderer/batch renderer/compare)
set(below_renderer/preview ${below_renderer/batch} renderer/batch renderer/plot)
set(below_renderer/bench ${below_renderer/golden} renderer/golden renderer/plot renderer/preview)
set(below_renderer/cli ${below_renderer/bench} renderer/bench)
set(opencl_free renderer/util renderer/plot renderer/job renderer/batch renderer/compare
    renderer/golden renderer/preview)

file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/kernels/*.h ${ROOT}/kernels/*.cpp ${ROOT}/kernels/*.cl
     ${ROOT}/bvh/*.h ${ROOT}/bvh/*.cpp
     ${ROOT}/sequences/*.h ${ROOT}/sequences/*.cpp
     ${ROOT}/renderer/*.h ${ROOT}/renderer/*.cpp)
list(SORT sources)

set(problems "")
set(misplaced "")
set(checked 0)
foreach(file IN LISTS sources)
    layer_of(${file} from)
    if(file MATCHES "^renderer/[^/]+$")
        list(APPEND misplaced ${file})
    endif()
    get_filename_component(dir ${file} DIRECTORY)
    # The file's lines as a list: ';' would split a line, and an unmatched '[' (in a comment,
    # say) or a line-ending '\' would join the lines after it into one element, hiding their
    # includes.
    file(READ ${ROOT}/${file} text)
    string(REPLACE "\\" "/" text "${text}")
    string(REPLACE ";" "," text "${text}")
    string(REPLACE "[" "(" text "${text}")
    string(REPLACE "]" ")" text "${text}")
    string(REPLACE "\n" ";" lines "${text}")
    set(line_no 0)
    set(includes_of_${file} "")
    foreach(line IN LISTS lines)
        math(EXPR line_no "${line_no} + 1")
        if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<(CL/[^>]+)>")
            list(APPEND includes_of_${file} "<${CMAKE_MATCH_1}>")
            continue()
        endif()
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
        list(APPEND includes_of_${file} ${included})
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
list(LENGTH problems upward)

# OpenCL reached through project includes: a breadth-first walk from each file of the
# OpenCL-free folders, remembering who included what, so that the chain can be named.
set(opencl_problems "")
foreach(file IN LISTS sources)
    layer_of(${file} from)
    if(NOT from IN_LIST opencl_free)
        continue()
    endif()
    set(queue ${file})
    set(seen ${file})
    set(found "")
    while(queue AND NOT found)
        list(POP_FRONT queue current)
        foreach(next IN LISTS includes_of_${current})
            if(next IN_LIST seen)
                continue()
            endif()
            list(APPEND seen ${next})
            set(parent_of_${next} ${current})
            if(next MATCHES "^<CL/" OR next STREQUAL "kernels/host/opencl.h")
                set(found ${next})
                break()
            endif()
            list(APPEND queue ${next})
        endforeach()
    endwhile()
    if(found)
        set(chain ${found})
        set(at ${found})
        while(NOT at STREQUAL file)
            set(at ${parent_of_${at}})
            list(PREPEND chain ${at})
        endwhile()
        list(JOIN chain " -> " text)
        list(APPEND opencl_problems "${file}: reaches OpenCL (${from} holds none): ${text}")
    endif()
    foreach(s IN LISTS seen)
        unset(parent_of_${s})
    endforeach()
endforeach()
list(LENGTH opencl_problems reaching)

list(LENGTH misplaced loose)

list(LENGTH sources file_count)
if(problems OR misplaced OR opencl_problems)
    set(text "")
    if(problems)
        list(JOIN problems "\n" lines)
        string(APPEND text "${upward} include(s) point up a layer:\n${lines}\n")
    endif()
    if(misplaced)
        list(JOIN misplaced "\n" lines)
        string(APPEND text "${loose} source file(s) in the renderer/ root, which holds only "
                           "folders:\n${lines}\n")
    endif()
    if(opencl_problems)
        list(JOIN opencl_problems "\n" lines)
        string(APPEND text "${reaching} file(s) reach OpenCL:\n${lines}\n")
    endif()
    message(NOTICE "${text}")
    message(FATAL_ERROR "layers: ${upward} of ${checked} includes point up, ${loose} file(s) in "
                        "the renderer/ root, ${reaching} file(s) reach OpenCL")
endif()
message(STATUS "layers: ${checked} includes in ${file_count} files point down or sideways, "
               "and none of ${opencl_free} reaches OpenCL")
