# reel_compare: two renders (files or output folders) compared frame by frame through
# OpenImageIO's ImageBufAlgo::compare: the measures, the thresholds' verdict, false-colour
# difference images, the table and JSON of `reel compare` and `reel golden check`.
add_library(reel_compare STATIC
    comparison.cpp
    difference_image.cpp
    frame_files.cpp
    image_difference.cpp)
reel_target_defaults(reel_compare)
target_link_libraries(reel_compare PUBLIC reel_job reel_batch OpenImageIO::OpenImageIO
    nlohmann_json::nlohmann_json)
