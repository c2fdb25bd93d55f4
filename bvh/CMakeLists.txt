# reel_bvh: builders, validation and SAH metrics. No image or file-format dependency: it
# needs only libOpenCL (through reel_cl) and, optionally, Embree for the baseline builder.
add_library(reel_bvh STATIC
    binned_cpu_builder.cpp
    build_settings.cpp
    builder.cpp
    builder_adapters.cpp
    device_bvh.cpp
    device_tree_stats.cpp
    gpu_build_buffers.cpp
    gpu_build_kernels.cpp
    gpu_builder.cpp
    gpu_launch_plan.cpp
    gpu_launch_shape.cpp
    lbvh_builder.cpp
    lbvh_launch_plan.cpp
    level_grid.cpp
    require_finite.cpp
    sweep_builder.cpp
    tree_hash.cpp
    tree_stats.cpp
    validate.cpp)
reel_target_defaults(reel_bvh)
target_link_libraries(reel_bvh PUBLIC reel_cl)
if(REEL_WITH_EMBREE)
    target_sources(reel_bvh PRIVATE embree_builder.cpp)
    target_link_libraries(reel_bvh PUBLIC embree)
    target_compile_definitions(reel_bvh PUBLIC REEL_WITH_EMBREE=1)
endif()
