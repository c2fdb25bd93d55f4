# End-to-end checks of the `reel` executable: exit codes and one-line errors.
add_test(NAME cli.help COMMAND reel --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "devices" LABELS cli)

add_test(NAME cli.devices_lists_a_device COMMAND reel devices)
set_tests_properties(cli.devices_lists_a_device PROPERTIES
    PASS_REGULAR_EXPRESSION "reel would use \\[[0-9]+\\]" LABELS cli)

# REEL_DEVICE naming nothing must fail with one line that names the request.
add_test(NAME cli.unknown_device_fails COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> -DARGS=devices -DENV=REEL_DEVICE=nonexistent
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: REEL_DEVICE='nonexistent' matches no OpenCL"
    -DEXPECT_ONE_LINE=1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.unknown_device_fails PROPERTIES LABELS cli)

add_test(NAME cli.unknown_command_is_usage_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> -DARGS=no-such-command -DEXPECT_EXIT=2
    "-DEXPECT_STDERR=subcommand|no-such-command"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.unknown_command_is_usage_error PROPERTIES LABELS cli)

# A kernel that does not compile (REEL_KERNEL_DIR pointing at a broken source) must end in a
# clean error that shows the compiler's log, not a crash. (PoCL's compiler also prints
# "1 error generated." on stderr by itself, so the line is not anchored.)
set(broken_kernels ${CMAKE_CURRENT_BINARY_DIR}/broken_kernels)
file(MAKE_DIRECTORY ${broken_kernels}/build)
file(WRITE ${broken_kernels}/build/gpu_builder.cl
    "__kernel void prim_bounds(__global int* x) { x[0] = this_is_not_declared; }\n")
add_test(NAME cli.broken_kernel_shows_build_log COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=bvh,builtin:sphere-field:n=100"
    -DENV=REEL_KERNEL_DIR=${broken_kernels} -DEXPECT_EXIT=1
    "-DEXPECT_STDERR=error: kernel build/gpu_builder.cl failed to compile.*this_is_not_declared"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.broken_kernel_shows_build_log PROPERTIES LABELS cli)

add_test(NAME cli.bvh_unknown_builtin_is_one_line_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=bvh,builtin:no-such-mesh" -DEXPECT_EXIT=1
    "-DEXPECT_STDERR=^error: .*no-such-mesh" -DEXPECT_ONE_LINE=1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.bvh_unknown_builtin_is_one_line_error PROPERTIES LABELS cli)

add_test(NAME cli.bvh_missing_file_is_one_line_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=bvh,/nonexistent/mesh.obj" -DEXPECT_EXIT=1
    "-DEXPECT_STDERR=^error: .*/nonexistent/mesh.obj" -DEXPECT_ONE_LINE=1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.bvh_missing_file_is_one_line_error PROPERTIES LABELS cli)

add_test(NAME cli.bvh_bad_bins_is_one_line_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=bvh,builtin:sphere-field:n=100,--bins,2"
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: bvh.bins must be 4..64" -DEXPECT_ONE_LINE=1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.bvh_bad_bins_is_one_line_error PROPERTIES LABELS cli)

# reel bvh on a real asset: valid, and JSON that names the stages.
add_test(NAME cli.bvh_json_on_an_asset COMMAND reel bvh
    ${PROJECT_SOURCE_DIR}/../shared/data/obj/bunny.obj --json --repeat 1)
set_tests_properties(cli.bvh_json_on_an_asset PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "\"small_ms\".*\"valid\": true")

# reel info: glTF animations, a builtin clip's features, an OBJ sequence job, JSON, errors.
add_test(NAME cli.info_box_animated COMMAND reel info
    ${PROJECT_SOURCE_DIR}/../shared/data/gltf/BoxAnimated/BoxAnimated.glb)
set_tests_properties(cli.info_box_animated PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "frames +89 at 24 fps.*triangles +254 per frame, sampled at 50 of 89 frames.*rotation LINEAR")
add_test(NAME cli.info_interpolation_test_json COMMAND reel info --json --fps 30
    ${PROJECT_SOURCE_DIR}/../shared/data/gltf/InterpolationTest/InterpolationTest.glb)
set_tests_properties(cli.info_interpolation_test_json PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"fps\": 30.0.*\"name\": \"CubicSpline Scale\".*\"interpolation\": \"CUBICSPLINE\"")
add_test(NAME cli.info_builtin_clip_defines COMMAND reel info builtin:demo:detail=0.1)
set_tests_properties(cli.info_builtin_clip_defines PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "defines +-D REEL_HAS_NORMALS -D REEL_HAS_MIRROR -D REEL_HAS_REFRACTION")
add_test(NAME cli.info_obj_sequence_job COMMAND reel info
    ${PROJECT_SOURCE_DIR}/configs/obj-sequence/job.yaml)
set_tests_properties(cli.info_obj_sequence_job PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "OBJ sequence, files 1..12.*frames +12 at 12 fps.*\\(frames 1..12\\).*mirror")
add_test(NAME cli.info_missing_pattern_is_one_line_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> "-DARGS=info,${CMAKE_CURRENT_BINARY_DIR}/f_%04d.obj"
    -DEXPECT_EXIT=1 "-DEXPECT_STDERR=^error: .*f_%04d.obj: no file matches the frame pattern"
    -DEXPECT_ONE_LINE=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.info_missing_pattern_is_one_line_error PROPERTIES LABELS cli)
