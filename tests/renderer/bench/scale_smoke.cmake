# Runs `reel bench scale` on a tiny procedural size and a real mesh file (MESH) with the
# default builders, then `reel bench report`; checks that scale.csv has one row per builder
# and point, that the file's row names it at its own triangle count, that the ratios to
# Embree and Mtris/s are there, that every builder's tree is cast, that Embree's scene builds
# (embree-scene, embree-scene-low) have a time, a cast of the primary rays and no tree, and
# that the report holds the side-by-side and paper tables.
include("${CMAKE_CURRENT_LIST_DIR}/../../support/run_reel.cmake")
file(REMOVE_RECURSE "${OUT}")
run_reel(bench scale --sizes 1000 --files "${MESH}" --repeat 1 --out "${OUT}")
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
    # frame_over_low (nan without the embree-scene-low anchor), no Whitted traces (nan)
    if(NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},${builder},[^\n]*,1,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[0-9.e+-]+,230400,[0-9.e+-]+,[0-9.e+-]+,[^,\n]+,nan,nan,nan\n")
        message(FATAL_ERROR "scale.csv lacks a valid ${builder} row for ${MESH}:\n${csv}")
    endif()
endforeach()
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1,")
    message(FATAL_ERROR "the embree row's ratio to embree is not 1:\n${csv}")
endif()
# The anchors: a time, its ratio to itself 1, no SAH and no validity (reel cannot read their
# trees), and a cast of the 640x360 primary rays into their tree.
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree-scene,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1,nan,nan,[^\n]*,,host,0,nan,nan,nan,[0-9.e+-]+,[0-9.e+-]+,230400,nan,[0-9.e+-]+,[0-9.e+-]+,nan,nan,nan\n")
    message(FATAL_ERROR "the embree-scene row is not a timed anchor without a tree:\n${csv}")
endif()
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree-scene-low,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,nan,nan,[^\n]*,,host,0,nan,nan,nan,1,[0-9.e+-]+,230400,nan,[0-9.e+-]+,1,nan,nan,nan\n")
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
    if(NOT whitted_csv MATCHES "\nbuiltin:sphere-field,procedural,[0-9]+,${builder},[^\n]*,[0-9.e+-]+,230400,[0-9.e+-]+,[0-9.e+-]+,nan,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+\n")
        message(FATAL_ERROR "scale.csv lacks the Whitted traces of the ${builder} tree:\n${whitted_csv}")
    endif()
endforeach()
execute_process(COMMAND "${REEL}" bench scale --sizes 1000 --builders binned-cpu --whitted
                        --repeat 1 --out "${OUT}/no_device"
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "^error: --whitted: [^\n]*\n$")
    message(FATAL_ERROR "--whitted without a device builder: rc ${rc}, stderr:\n${err}")
endif()
