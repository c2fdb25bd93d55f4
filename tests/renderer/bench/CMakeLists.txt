# reel bench's own logic (its CSV columns, the bytes model, Pareto selection, ray-rate derivation,
# the report from fixture CSVs), the primary cast it times against Embree (hits checked ray
# by ray on PoCL) and the kept dynamic LOW Embree scene (hits against a HIGH scene's). Benchmarks themselves are never timed assertions.
reel_add_test_binary(reel_bench_tests
    SOURCES bench_csv_test.cpp bytes_model_test.cpp embree_dynamic_scene_test.cpp
            gpu_time_model_test.cpp instanced_meshes_test.cpp lbvh_time_model_test.cpp
            pareto_test.cpp
            primary_cast_test.cpp report_test.cpp scale_error_test.cpp trace_bench_test.cpp
            trace_kernel_args_test.cpp
    LIBS reel_bench reel_renderer_fixtures
    LABELS bench)

# End to end on a tiny scene: `reel bench build` then `reel bench report` on its output; the
# files must exist and be well formed (a few seconds).
add_test(NAME bench.build_and_report_smoke COMMAND ${CMAKE_COMMAND}
    -DREEL=$<TARGET_FILE:reel> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.cmake)
set_tests_properties(bench.build_and_report_smoke PROPERTIES LABELS "bench;cli;e2e" TIMEOUT 60)

# `reel bench scale` on a tiny procedural size and a real mesh, all default builders, then
# the report: CSV rows per builder and point, ratio to Embree, the paper table (seconds).
if(REEL_WITH_EMBREE)
    set(bench_with_embree 1)
else()
    set(bench_with_embree 0)
endif()
add_test(NAME bench.scale_real_mesh_and_report COMMAND ${CMAKE_COMMAND}
    -DREEL=$<TARGET_FILE:reel> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scale_smoke
    -DMESH=${REEL_SHARED_DATA_DIR}/obj/teapot.obj -DMESH_TRIANGLES=992
    -DWITH_EMBREE=${bench_with_embree}
    -DCANDIDATES=${PROJECT_SOURCE_DIR}/renderer/bench/results/candidates.csv
    -P ${CMAKE_CURRENT_SOURCE_DIR}/scale_smoke.cmake)
set_tests_properties(bench.scale_real_mesh_and_report PROPERTIES LABELS "bench;cli;e2e" TIMEOUT 60)

# `reel bench trace` on a tiny scene, then the report: trace.csv is one
# well-formed row, the cast's hits match Embree's ray by ray (when built with Embree).
add_test(NAME bench.trace_and_report_smoke COMMAND ${CMAKE_COMMAND}
    -DREEL=$<TARGET_FILE:reel> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace_smoke
    -DWITH_EMBREE=${bench_with_embree}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/trace_smoke.cmake)
set_tests_properties(bench.trace_and_report_smoke PROPERTIES LABELS "bench;cli;e2e" TIMEOUT 60)

# A mesh file that does not exist: one line naming it, exit 1, before anything is built.
reel_add_failure_test(bench.scale_missing_file_is_one_line_error
    ARGS "bench,scale,--sizes,1000,--files,${REEL_SHARED_DATA_DIR}/obj/teapot.obj,/nonexistent/mesh.obj"
    EXIT 1 STDERR "^error: .*/nonexistent/mesh.obj" ONE_LINE)
set_tests_properties(bench.scale_missing_file_is_one_line_error PROPERTIES LABELS "bench;cli"
    TIMEOUT 30)

# Mesh files alone (--sizes none), a host builder only: machine.csv is still written and the
# report works; --files takes ';' like `bench trace --scenes`, and spaces as before.
add_test(NAME bench.scale_files_only_host_builder COMMAND ${CMAKE_COMMAND}
    -DREEL=$<TARGET_FILE:reel> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scale_files_only
    -DMESH_A=${REEL_SHARED_DATA_DIR}/obj/teapot.obj
    -DMESH_B=${REEL_SHARED_DATA_DIR}/gltf/Box/Box.glb
    -P ${CMAKE_CURRENT_SOURCE_DIR}/scale_files_only.cmake)
set_tests_properties(bench.scale_files_only_host_builder PROPERTIES LABELS "bench;cli;e2e"
    TIMEOUT 60)

# --sizes none and no --files: one line saying there is nothing to measure, exit 1.
reel_add_failure_test(bench.scale_nothing_to_measure_is_one_line_error
    ARGS "bench,scale,--sizes,none"
    EXIT 1 STDERR "^error: nothing to measure" ONE_LINE)
set_tests_properties(bench.scale_nothing_to_measure_is_one_line_error PROPERTIES
    LABELS "bench;cli" TIMEOUT 30)

# 'none' beside triangle counts, or a count that is not a number: one line, exit 1.
reel_add_failure_test(bench.scale_bad_sizes_is_one_line_error
    ARGS "bench,scale,--sizes,1000,none"
    EXIT 1 STDERR "^error: --sizes: 'none' stands alone" ONE_LINE)
set_tests_properties(bench.scale_bad_sizes_is_one_line_error PROPERTIES LABELS "bench;cli"
    TIMEOUT 30)
