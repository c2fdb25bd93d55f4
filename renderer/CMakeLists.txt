find_package(CLI11 REQUIRED)

add_executable(reel
    cli/main.cpp
    cli/devices_command.cpp)
reel_target_defaults(reel)
target_compile_definitions(reel PRIVATE REEL_VERSION="${PROJECT_VERSION}")
target_link_libraries(reel PRIVATE reel_cl CLI11::CLI11)
