find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(reel
    cli/main.cpp
    cli/bench_command.cpp
    cli/bvh_command.cpp
    cli/devices_command.cpp)
reel_target_defaults(reel)
target_compile_definitions(reel PRIVATE REEL_VERSION="${PROJECT_VERSION}")
target_link_libraries(reel PRIVATE reel_bvh reel_sequences reel_cl CLI11::CLI11
    nlohmann_json::nlohmann_json)
