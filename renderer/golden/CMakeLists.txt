# reel_golden: golden-image tests of a user's clip (`reel golden record` / `check`): the
# manifest beside the goldens, recording through the frame loop, and checking a fresh render
# against them with reel_compare.
add_library(reel_golden STATIC golden.cpp golden_manifest.cpp)
reel_target_defaults(reel_golden)
target_link_libraries(reel_golden PUBLIC reel_compare reel_batch reel_job PRIVATE yaml-cpp)
