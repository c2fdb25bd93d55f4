# The `reel` executable: subcommand dispatch (CLI11) and the one place that catches errors.
add_executable(reel
    main.cpp
    bench_command.cpp
    bench_core_commands.cpp
    bench_subcommands.cpp
    bvh_command.cpp
    compare_command.cpp
    devices_command.cpp
    golden_command.cpp
    info_command.cpp
    preview_command.cpp
    render_command.cpp
    stats_command.cpp)
reel_target_defaults(reel)
target_compile_definitions(reel PRIVATE REEL_VERSION="${PROJECT_VERSION}")
target_link_libraries(reel PRIVATE reel_golden reel_compare reel_preview reel_batch reel_job reel_bench reel_bvh reel_sequences reel_cl
    reel_util CLI11::CLI11 nlohmann_json::nlohmann_json)

# The build benchmarks alone, for a GPU machine without packages: no OpenImageIO, yaml-cpp or
# renderer; with -DREEL_WITH_EMBREE=OFF no Embree/TBB either. libstdc++ and libgcc are linked
# statically so the binary does not depend on the target's C++ runtime
# (tests/gpu/bench-on-device.sh).
add_executable(reel-bench-gpu bench_gpu_main.cpp bench_core_commands.cpp)
reel_target_defaults(reel-bench-gpu)
target_link_libraries(reel-bench-gpu PRIVATE reel_bench_core CLI11::CLI11)
target_link_options(reel-bench-gpu PRIVATE -static-libstdc++ -static-libgcc)

# Both executables land in <build>/renderer/, where README.md, the Makefile and
# tests/gpu/bench-on-device.sh (and users' scripts) have always found them.
set_target_properties(reel reel-bench-gpu PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/renderer)
