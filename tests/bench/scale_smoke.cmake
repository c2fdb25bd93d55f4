# Runs `reel bench scale` on a tiny procedural size and a real mesh file (MESH) with the
# default builders, then `reel bench report`; checks that scale.csv has one row per builder
# and point, that the file's row names it at its own triangle count, that the ratio to Embree
# and Mtris/s are there, and that the report holds the side-by-side and paper tables.
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${REEL}" bench scale --sizes 1000 --files "${MESH}" --repeat 1
                        --out "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "reel bench scale failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND "${REEL}" bench report "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "reel bench report failed (${rc}): ${out}${err}")
endif()

file(STRINGS "${OUT}/scale.csv" lines)
list(GET lines 0 header)
if(NOT header MATCHES "^mesh,source,triangles,builder,build_ms_median,build_ms_min,mtris_per_s,ratio_to_embree,")
    message(FATAL_ERROR "unexpected scale.csv header: ${header}")
endif()
# The default builders, each on both points: embree and embree-medium when built with Embree.
set(builders gpu binned-cpu sweep)
if(WITH_EMBREE)
    list(APPEND builders embree embree-medium)
endif()
list(LENGTH builders n_builders)
math(EXPR expected "2 * ${n_builders} + 1")
list(LENGTH lines count)
if(NOT count EQUAL expected)
    message(FATAL_ERROR "scale.csv has ${count} lines, expected ${expected}:\n${lines}")
endif()
file(READ "${OUT}/scale.csv" csv)
foreach(builder ${builders})
    if(NOT csv MATCHES "\nbuiltin:sphere-field,procedural,[0-9]+,${builder},")
        message(FATAL_ERROR "scale.csv lacks the procedural ${builder} row:\n${csv}")
    endif()
    # ...,valid (1),device,bytes_moved,bytes_floor_ms,launch_floor_ms,ratio_to_floor
    if(NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},${builder},[^\n]*,1,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+,[^,\n]+\n")
        message(FATAL_ERROR "scale.csv lacks a valid ${builder} row for ${MESH}:\n${csv}")
    endif()
endforeach()
if(WITH_EMBREE AND NOT csv MATCHES "\n${MESH},file,${MESH_TRIANGLES},embree,[0-9.e+-]+,[0-9.e+-]+,[0-9.e+-]+,1,")
    message(FATAL_ERROR "the embree row's ratio to embree is not 1:\n${csv}")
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
    string(FIND "${report}" "gpu time / embree-medium" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks the ratio to embree-medium:\n${report}")
    endif()
endif()
