# `reel render` as child processes, the way a farm runs it (REEL_BINARY names the binary,
# which must be built first): four shards rendering at once against one process, renders
# interrupted by SIGINT/SIGTERM and resumed, and output.movie and `reel preview` with a working,
# a missing and a failing ffmpeg. Slow, so labelled e2e (tests/CMakeLists.txt).
reel_add_test_binary(reel_cli_process_tests
    SOURCES farm_test.cpp interrupt_test.cpp movie_test.cpp shared_folder_test.cpp
    LIBS reel_batch reel_plot OpenImageIO::OpenImageIO
    LABELS cli)
target_compile_definitions(reel_cli_process_tests PRIVATE REEL_BINARY="$<TARGET_FILE:reel>")
add_dependencies(reel_cli_process_tests reel)
set_property(DIRECTORY PROPERTY LABELS e2e)
