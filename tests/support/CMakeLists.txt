# Shared test helpers. Most are header-only (scratch folders, data paths, error text, the demo
# job, child processes, a tiny glTF writer); the renderer fixtures build and render scenes on
# the OpenCL device for tests/renderer and tests/hard_cases.
add_library(reel_renderer_fixtures STATIC renderer_fixtures.cpp)
reel_target_defaults(reel_renderer_fixtures)
target_link_libraries(reel_renderer_fixtures PUBLIC reel_trace GTest::gtest)
