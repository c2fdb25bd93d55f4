# Job files, EXR/PNG/CSV outputs, the writer thread, builtin:demo and the frame loop end to end
# (the last needs the OpenCL device: PoCL here). OpenImageIO::OpenImageIO is imported GLOBAL by
# renderer/CMakeLists.txt; the tests read frames back with it. scene_info_test parses JSON.
find_package(nlohmann_json 3 REQUIRED)
reel_add_test_binary(reel_render_io_tests
    SOURCES
        exr_writer_test.cpp
        frame_loop_test.cpp
        frame_writer_test.cpp
        job_test.cpp
        scene_info_test.cpp
        sequence_test.cpp
        stats_csv_test.cpp
    LIBS reel_renderer OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
    LABELS render_io)

# `reel render` from the outside: exit codes and one-line errors, dry runs.
set(reel_expect_failure ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
add_test(NAME render_io.cli_schema_error_is_one_line COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--set,image.width=0"
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: --set image.width=0: image.width: must be 1..16384"
    -DEXPECT_ONE_LINE=1 -P ${reel_expect_failure})
add_test(NAME render_io.cli_resume_excludes_overwrite COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--resume,--overwrite"
    -DEXPECT_EXIT=2 "-DEXPECT_STDERR=excludes" -P ${reel_expect_failure})
add_test(NAME render_io.cli_dry_run_lists_frames
    COMMAND reel render ${PROJECT_SOURCE_DIR}/configs/demo.yaml --dry-run --frames 3-9:3)
set_tests_properties(render_io.cli_dry_run_lists_frames PROPERTIES
    PASS_REGULAR_EXPRESSION "frames: {start: 3, end: 9, step: 3, missing: error}.*# 3 frames: 3, 6, 9")
# gltf_scene from --set: the dry run writes it back and opens that scene; a scene the file does
# not have, or a chosen scene for an input that is not glTF, is one line naming the job's scene.
add_test(NAME render_io.cli_dry_run_shows_gltf_scene
    COMMAND reel render ${PROJECT_SOURCE_DIR}/configs/box-animated.yaml --dry-run
        --set gltf_scene=0)
set_tests_properties(render_io.cli_dry_run_shows_gltf_scene PROPERTIES
    PASS_REGULAR_EXPRESSION "\nanimation: 0\ngltf_scene: 0\n.*# scene: BoxAnimated.glb .glTF,")
add_test(NAME render_io.cli_unknown_gltf_scene_is_one_line COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel>
    "-DARGS=render,${PROJECT_SOURCE_DIR}/configs/box-animated.yaml,--dry-run,--set,gltf_scene=Night"
    -DEXPECT_EXIT=1
    "-DEXPECT_STDERR=^error: .*box-animated.yaml:[0-9]+:[0-9]+: scene: .*BoxAnimated.glb: no scene 'Night' .scenes: 0 .unnamed.."
    -DEXPECT_ONE_LINE=1 -P ${reel_expect_failure})
add_test(NAME render_io.cli_gltf_scene_of_a_builtin_is_one_line COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel>
    "-DARGS=render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--dry-run,--set,gltf_scene=1"
    -DEXPECT_EXIT=1
    "-DEXPECT_STDERR=^error: .*demo.yaml:[0-9]+:[0-9]+: scene: builtin:demo: has no glTF scene '1'"
    -DEXPECT_ONE_LINE=1 -P ${reel_expect_failure})
set_tests_properties(render_io.cli_schema_error_is_one_line render_io.cli_resume_excludes_overwrite
    render_io.cli_dry_run_lists_frames render_io.cli_dry_run_shows_gltf_scene
    render_io.cli_unknown_gltf_scene_is_one_line render_io.cli_gltf_scene_of_a_builtin_is_one_line
    PROPERTIES LABELS render_io)
