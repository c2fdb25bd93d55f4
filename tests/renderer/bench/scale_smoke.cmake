# Runs `reel bench scale` on a tiny procedural size and a real mesh file (MESH) with the
# default builders, then `reel bench report`; checks that scale.csv has one row per builder
# and point, that the file's row names it at its own triangle count, that the ratios to
# Embree and Mtris/s are there, that every builder's tree is cast, that Embree's scene builds
# (embree-scene, embree-scene-low) have a time, a cast of the primary rays and no tree, and
# that the report holds the side-by-side and paper tables. Every tree's image error against the
# reference tree's (sweep's, else gpu's) is there and small, the speed-vs-error plots are drawn
# (with the recorded candidates, CANDIDATES) and a bad --candidates file is a one-line error.
include("${CMAKE_CURRENT_LIST_DIR}/../../support/run_reel.cmake")
file(REMOVE_RECURSE "${OUT}")
find_program(GNUPLOT gnuplot)

# A scale.csv cell that must be a number within [0, `limit`] (nan and inf are not).
function(expect_at_most what value limit)
    if(NOT value MATCHES "^[0-9][0-9.e+-]*$" OR value LESS 0 OR value GREATER limit)
        message(FATAL_ERROR "${what} is '${value}', not a number within [0, ${limit}]")
    endif()
endfunction()

# Each builder's row of `csv` at `mesh_prefix` (its mesh,source,triangles cells) ends with its
# image error against `reference`'s tree: hit_mismatch at most 0.001 (trees differ only in
# ties), and with `whitted` an spp-4 RMSE within [0, 1], else nan.
function(expect_image_error csv mesh_prefix reference whitted)
    foreach(builder ${ARGN})
        if(NOT csv MATCHES "\n${mesh_prefix},${builder},[^\n]*,${reference},([^,\n]*),([^,\n]*)\n")
            message(FATAL_ERROR "the ${builder} row lacks its error against ${reference}:\n${csv}")
        endif()
        set(rmse "${CMAKE_MATCH_2}")
        expect_at_most("${builder}'s hit_mismatch" "${CMAKE_MATCH_1}" 0.001)
        if(whitted)
            expect_at_most("${builder}'s whitted_rmse_spp4" "${rmse}" 1)
        elseif(NOT rmse STREQUAL "nan")
            message(FATAL_ERROR "${builder}'s whitted_rmse_spp4 is '${rmse}' without --whitted")
        endif()
    endforeach()
endfunction()
run_reel(bench scale --sizes 1000 --files "${MESH}" --repeat 1 --candidates "${CANDIDATES}"
         --out "${OUT}")
# The run keeps its candidates beside scale.csv, and the report redraws the plots from the
# folder alone: the front's points below come from the report's drawing, not the run's.
file(READ "${CANDIDATES}" candidates_given)
file(READ "${OUT}/candidates.csv" candidates_kept)
if(NOT candidates_kept STREQUAL candidates_given)
    message(FATAL_ERROR "the run kept other candidates than it was given:\n${candidates_kept}")
endif()
file(REMOVE "${OUT}/scale_front.dat" "${OUT}/scale_frame_error.dat")
run_reel(bench report "${OUT}")

file(STRINGS "${OUT}/scale.csv" lines)
list(GET lines 0 header)
if(NOT header MATCHES "^mesh,source,triangles,builder,build_ms_median,build_ms_min,mtris_per_s,ratio_to_embree,ratio_to_embree_scene,sah_cost,")
    message(FATAL_ERROR "unexpected scale.csv header: ${header}")
endif()
# The default builders, each on both points: embree and embree-medium when built with Embree.
set(builders gpu binned-cpu sweep)
if(WITH_EMBREE)
    list(APPEND builders embree embree-medium)
endif()
list(LENGTH builders n_builders)
set(rows_per_point ${n_builders})
if(WITH_EMBREE)
    math(EXPR rows_per_point "${n_builders} + 2")  # and the embree-scene(-low) anchors
endif()
math(EXPR expected "2 * ${rows_per_point} + 1")
list(LENGTH lines count)
if(NOT count EQUAL expected)
    message(FATAL_ERROR "scale.csv has ${count} lines, expected ${expected}:\n${lines}")
endif()
file(READ "${OUT}/scale.csv" csv)
foreach(builder ${builders})
    if(NOT csv MATCHES "\nbuiltin:sphere-field,procedural,[0-9]+,${builder},")
        message(FATAL_ERROR "scale.csv lacks the procedural ${builder} row:\n${csv}")
    endif()
    # ...,valid (1),device,bytes_moved,bytes_floor_ms,launch_floor_ms,ratio_to_floor,
    # ratio_to_embree_scene_low, then reel's cast of the 640x360 primary rays into the tree
    # (the gpu builder opened a device): cast_ms, cast_rays, layout_ms, frame_ms,
    # frame_over_low (nan without the embree-scene-low anchor), no Whitted traces (nan), the
    # image error against sweep's tree: error_reference, hit_mismatch, no Whitted RMSE (nan)
    if(NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},${builder},[^\n]*,1,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[0-9.e+-]+,230400,[0-9.e+-]+,[0-9.e+-]+,[^,\n]+,nan,nan,nan,sweep,[0-9.e+-]+,nan\n")
        message(FATAL_ERROR "scale.csv lacks a valid ${builder} row for ${MESH}:\n${csv}")
    endif()
endforeach()
expect_image_error("${csv}" "builtin:sphere-field,procedural,[0-9]+" sweep 0 ${builders})
expect_image_error("${csv}" "${MESH},file,${MESH_TRIANGLES}" sweep 0 ${builders})
# The speed-vs-error plots: the points and scripts always, the PNGs with gnuplot; the front
# has the recorded candidate.
foreach(plot scale_frame_error scale_front)
    if(NOT EXISTS "${OUT}/${plot}.dat" OR NOT EXISTS "${OUT}/${plot}.gp")
        message(FATAL_ERROR "${plot}.dat or .gp is missing from ${OUT}")
    endif()
    if(GNUPLOT AND NOT EXISTS "${OUT}/${plot}.png")
        message(FATAL_ERROR "${plot}.png was not drawn, with gnuplot at ${GNUPLOT}")
    endif()
endforeach()
file(READ "${OUT}/scale_front.dat" front)
if(NOT front MATCHES "# lbvh-wide, sphere-field \\(candidate, not kept\\)\n1.216 47 \"1.0M\"\n")
    message(FATAL_ERROR "scale_front.dat lacks the lbvh-wide candidate:\n${front}")
endif()
file(READ "${OUT}/scale_frame_error.dat" frame_error)
if(NOT frame_error MATCHES "# gpu, teapot.obj \\(mismatch <= [^\n]*\n[0-9.e+-]+ [0-9.e+-]+ \"${MESH_TRIANGLES}\"\n")
    message(FATAL_ERROR "scale_frame_error.dat lacks the gpu tree's point on the teapot:\n${frame_error}")
endif()
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1,")
    message(FATAL_ERROR "the embree row's ratio to embree is not 1:\n${csv}")
endif()
# The anchors: a time, its ratio to itself 1, no SAH and no validity (reel cannot read their
# trees), and a cast of the 640x360 primary rays into their tree.
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree-scene,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1,nan,nan,[^\n]*,,host,0,nan,nan,nan,[0-9.e+-]+,[0-9.e+-]+,230400,nan,[0-9.e+-]+,[0-9.e+-]+,nan,nan,nan,,nan,nan\n")
    message(FATAL_ERROR "the embree-scene row is not a timed anchor without a tree:\n${csv}")
endif()
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree-scene-low,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,nan,nan,[^\n]*,,host,0,nan,nan,nan,1,[0-9.e+-]+,230400,nan,[0-9.e+-]+,1,nan,nan,nan,,nan,nan\n")
    message(FATAL_ERROR "the embree-scene-low row is not a timed, cast anchor without a tree:\n${csv}")
endif()

file(READ "${OUT}/report.md" report)
foreach(needle "## Build time against triangle count" "### Side by side" "gpu Mtris/s"
               "### Against the paper" "GTX 480" "| 174K | 40 |" "| 3.2M | 697 |" "${MESH}")
    string(FIND "${report}" "${needle}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks '${needle}':\n${report}")
    endif()
endforeach()
# The report links the speed-vs-error plots that the scale run drew.
if(GNUPLOT)
    foreach(png scale_frame_error.png scale_front.png)
        string(FIND "${report}" "(${png})" at)
        if(at EQUAL -1)
            message(FATAL_ERROR "report.md does not link ${png}:\n${report}")
        endif()
    endforeach()
endif()
if(WITH_EMBREE)
    string(FIND "${report}" "gpu time / embree-scene" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks the ratio to embree-scene:\n${report}")
    endif()
    string(FIND "${report}" "gpu time / embree-scene-low" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks the ratio to embree-scene-low:\n${report}")
    endif()
    string(FIND "${report}" "gpu time / embree-medium" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks the ratio to embree-medium:\n${report}")
    endif()
endif()

# --whitted: every builder's tree also traced by the Whitted kernel at spp 1, 4 and 16 (the
# last three columns); without a device builder among --builders it is a one-line error.
run_reel(bench scale --sizes 1000 --builders gpu,lbvh,binned-cpu --whitted --repeat 1
         --out "${OUT}/whitted")
file(READ "${OUT}/whitted/scale.csv" whitted_csv)
foreach(builder gpu lbvh binned-cpu)
    if(NOT whitted_csv MATCHES "\nbuiltin:sphere-field,procedural,[0-9]+,${builder},[^\n]*,[0-9.e+-]+,230400,[0-9.e+-]+,[0-9.e+-]+,nan,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,gpu,[^,\n]*,[^,\n]*\n")
        message(FATAL_ERROR "scale.csv lacks the Whitted traces of the ${builder} tree:\n${whitted_csv}")
    endif()
endforeach()
# Without sweep, gpu's tree is the reference.
expect_image_error("${whitted_csv}" "builtin:sphere-field,procedural,[0-9]+" gpu 1 gpu lbvh binned-cpu)
execute_process(COMMAND "${REEL}" bench scale --sizes 1000 --builders binned-cpu --whitted
                        --repeat 1 --out "${OUT}/no_device"
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "^error: --whitted: [^\n]*\n$")
    message(FATAL_ERROR "--whitted without a device builder: rc ${rc}, stderr:\n${err}")
endif()

# A bad --candidates file: one line naming the file and the fault, exit 1, before anything is
# measured or written.
file(WRITE "${OUT}/bad_header.csv" "candidate,scene,triangles,build_ms\nx,y,1000,5\n")
file(WRITE "${OUT}/not_a_number.csv"
     "candidate,scene,triangles,build_ms,sah_over_sweep,note\nx,y,1000,fast,1.2,\n")
foreach(bad "bad_header.csv: the header is 'candidate,scene,triangles,build_ms', expected"
            "not_a_number.csv: row 1, column 'build_ms' is not a number: 'fast'"
            "missing.csv: cannot read")
    string(REGEX REPLACE ":.*" "" file "${bad}")
    execute_process(COMMAND "${REEL}" bench scale --sizes 1000 --builders binned-cpu --repeat 1
                            --candidates "${OUT}/${file}" --out "${OUT}/bad_candidates"
                    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
    if(rc EQUAL 0 OR NOT err MATCHES "^error: [^\n]*/${bad}[^\n]*\n$")
        message(FATAL_ERROR "--candidates ${file}: rc ${rc}, stderr:\n${err}")
    endif()
    if(EXISTS "${OUT}/bad_candidates")
        message(FATAL_ERROR "--candidates ${file} failed but wrote ${OUT}/bad_candidates")
    endif()
endforeach()

# A run without --candidates into the first run's folder drops the candidates kept there: they
# belonged to the scale.csv it replaces.
run_reel(bench scale --sizes 1000 --builders binned-cpu --repeat 1 --out "${OUT}")
if(EXISTS "${OUT}/candidates.csv")
    message(FATAL_ERROR "a run without --candidates kept an earlier run's candidates.csv")
endif()
