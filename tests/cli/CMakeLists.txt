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
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.unknown_device_fails PROPERTIES LABELS cli)

add_test(NAME cli.unknown_command_is_usage_error COMMAND ${CMAKE_COMMAND}
    -DCOMMAND=$<TARGET_FILE:reel> -DARGS=no-such-command -DEXPECT_EXIT=2
    "-DEXPECT_STDERR=subcommand|no-such-command"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(cli.unknown_command_is_usage_error PROPERTIES LABELS cli)
