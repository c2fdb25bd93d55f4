# reel_bvh: builders, validation and SAH metrics. No image or file-format dependency: it
# needs only libOpenCL (through reel_cl) and, optionally, Embree for the baseline builder.
add_library(reel_bvh STATIC
    build_settings.cpp)
reel_target_defaults(reel_bvh)
target_link_libraries(reel_bvh PUBLIC reel_cl)
