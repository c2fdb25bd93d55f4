# What `reel bench` measures and reports (renderer/cli/bench_*.cpp is the CLI glue). A tool of
# the product: it includes renderer/ and below, never renderer/cli.
# reel_bench_core: the build benchmarks (scale, build), the bytes model, the measured device
#   limits; CSV tables and gnuplot plots come from renderer/plot. Needs only the builder, the
#   sequences and OpenCL, so the minimal reel-bench-gpu can be carried to a bare GPU machine;
#   of reel_trace it uses the camera basis (to_trace_params) of the rays the Embree scene
#   anchors cast and the 8-wide layout of reel's own primary cast (primary_cast.cpp), which
#   need no packages beyond these.
# reel_bench: the trace and speed-vs-error benchmarks and the report, on top of the renderer;
#   image errors measured as `reel compare` measures them (renderer/compare), Embree as the
#   CPU anchor.
add_library(reel_bench_core STATIC
    build_bench.cpp
    bytes_model.cpp
    device_limits.cpp
    device_upload.cpp
    embree_cast.cpp
    embree_dynamic_scene.cpp
    embree_scene.cpp
    gpu_time_model.cpp
    instanced_meshes.cpp
    lbvh_time_model.cpp
    pareto.cpp
    primary_cast.cpp
    scale_bench.cpp
    scale_plots.cpp
    tree_error.cpp)
if(REEL_WITH_EMBREE)
    target_sources(reel_bench_core PRIVATE embree_device.cpp)
endif()
reel_target_defaults(reel_bench_core)
target_link_libraries(reel_bench_core PUBLIC reel_plot reel_bvh reel_sequences reel_cl reel_trace
    PRIVATE Threads::Threads)

add_library(reel_bench STATIC
    embree_anchor.cpp
    image_error.cpp
    report.cpp
    report_text.cpp
    scale_report.cpp
    speed_error.cpp
    trace_bench.cpp)
reel_target_defaults(reel_bench)
target_link_libraries(reel_bench PUBLIC reel_bench_core reel_trace reel_compare
    PRIVATE OpenImageIO::OpenImageIO Threads::Threads)
