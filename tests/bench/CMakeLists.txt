# reel bench's own logic (CSV files, the bytes model, Pareto selection, ray-rate derivation,
# the report from fixture CSVs). Benchmarks themselves are never timed assertions.
reel_add_test_binary(bench_test
    SOURCES bytes_model_test.cpp csv_table_test.cpp pareto_test.cpp report_test.cpp
            trace_bench_test.cpp
    LIBS reel_bench
    LABELS bench)

# End to end on a tiny scene: `reel bench build` then `reel bench report` on its output; the
# files must exist and be well formed (a few seconds).
add_test(NAME bench.build_and_report_smoke COMMAND ${CMAKE_COMMAND}
    -DREEL=$<TARGET_FILE:reel> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.cmake)
set_tests_properties(bench.build_and_report_smoke PROPERTIES LABELS "bench;cli" TIMEOUT 60)
