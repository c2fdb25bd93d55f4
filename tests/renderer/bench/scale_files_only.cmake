# `reel bench scale` on mesh files alone (--sizes none) with a host builder only, then
# `reel bench report`: the run opens no device, yet writes machine.csv (the CPU only), so
# the report works and says that no device was measured. --files takes a ';'-separated list
# like `bench trace --scenes`, and still the space-separated one. A machine.csv that an
# earlier command measured a device in is kept.
include("${CMAKE_CURRENT_LIST_DIR}/../../support/run_reel.cmake")

# Two rows (one per file, one builder) after the header.
function(expect_two_rows dir)
    file(STRINGS "${dir}/scale.csv" lines)
    list(LENGTH lines count)
    if(NOT count EQUAL 3)
        message(FATAL_ERROR "${dir}/scale.csv has ${count} lines, expected 3:\n${lines}")
    endif()
    file(READ "${dir}/scale.csv" csv)
    foreach(mesh "${MESH_A}" "${MESH_B}")
        if(NOT csv MATCHES "\n${mesh},file,[0-9]+,binned-cpu,")
            message(FATAL_ERROR "${dir}/scale.csv lacks the row of ${mesh}:\n${csv}")
        endif()
    endforeach()
endfunction()

file(REMOVE_RECURSE "${OUT}")
run_reel(bench scale --sizes none --files "${MESH_A};${MESH_B}" --builders binned-cpu
         --repeat 1 --out "${OUT}/semicolon")
expect_two_rows("${OUT}/semicolon")
if(NOT EXISTS "${OUT}/semicolon/machine.csv")
    message(FATAL_ERROR "bench scale without the gpu builder wrote no machine.csv")
endif()
run_reel(bench report "${OUT}/semicolon")
file(READ "${OUT}/semicolon/report.md" report)
foreach(needle "- OpenCL device: none." "## Build time against triangle count" "${MESH_A}")
    string(FIND "${report}" "${needle}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "report.md lacks '${needle}':\n${report}")
    endif()
endforeach()

# The space-separated form of --files, into a folder whose machine.csv names a device.
set(measured "cpu_model,cpu_threads,device,device_type,copy_gb_per_s,copy_bytes,launch_us,launch_sync_us\nTest CPU,2,Test Platform / Test Device,cpu,10,1048576,2,25\n")
file(WRITE "${OUT}/spaces/machine.csv" "${measured}")
run_reel(bench scale --sizes none --files "${MESH_A}" "${MESH_B}" --builders binned-cpu
         --repeat 1 --out "${OUT}/spaces")
expect_two_rows("${OUT}/spaces")
file(READ "${OUT}/spaces/machine.csv" kept)
if(NOT kept STREQUAL measured)
    message(FATAL_ERROR "bench scale without the gpu builder replaced a measured machine.csv:\n${kept}")
endif()
