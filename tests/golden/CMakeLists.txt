# Golden-image tests (label `golden`) over short clips, and the golden-update target that
# rewrites the committed images in images/ on purpose:
#     cmake --build build --target golden-update
# (or `reel_golden_update CLIP...` for some clips). See README.md here.
add_library(reel_golden_clips STATIC golden_clips.cpp image_compare.cpp)
reel_target_defaults(reel_golden_clips)
target_link_libraries(reel_golden_clips PUBLIC reel_batch reel_compare OpenImageIO::OpenImageIO)
target_compile_definitions(reel_golden_clips PRIVATE
    REEL_SHARED_DATA_DIR="${REEL_SHARED_DATA_DIR}"
    REEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

reel_add_test_binary(reel_golden_tests
    SOURCES golden_test.cpp
    LIBS reel_golden_clips
    LABELS golden)
target_compile_definitions(reel_golden_tests PRIVATE
    REEL_GOLDEN_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")

add_executable(reel_golden_update golden_update.cpp)
reel_target_defaults(reel_golden_update)
target_link_libraries(reel_golden_update PRIVATE reel_golden_clips)
target_compile_definitions(reel_golden_update PRIVATE REEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(golden-update
    COMMAND reel_golden_update
    COMMENT "Re-rendering the golden images into ${CMAKE_CURRENT_SOURCE_DIR}/images"
    USES_TERMINAL)
set_property(DIRECTORY PROPERTY LABELS e2e)
