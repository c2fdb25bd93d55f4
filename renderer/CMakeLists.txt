find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# reel_renderer: the Whitted tracer on OpenCL (kernels/trace/), its scene upload and the
# independent double-precision reference tracer used by the tests.
find_package(glm CONFIG REQUIRED)
add_library(reel_renderer STATIC
    exr_writer.cpp
    frame_loop.cpp
    frame_writer.cpp
    interrupt.cpp
    job.cpp
    job_overrides.cpp
    job_yaml.cpp
    primary_cast.cpp
    progress.cpp
    reference_tracer.cpp
    scene_info.cpp
    scene_upload.cpp
    shard.cpp
    stats_csv.cpp
    stats_merge.cpp
    device_rig.cpp
    tracer.cpp
    version.cpp
    wide_layout.cpp
    yaml_reader.cpp)
reel_target_defaults(reel_renderer)
target_link_libraries(reel_renderer PUBLIC reel_bvh reel_cl glm::glm)
# The frame loop and its files: job files (yaml-cpp), EXR/PNG frames (OpenImageIO), the
# writer thread, and the sequences it renders.
find_package(yaml-cpp REQUIRED)
# GLOBAL so tests/render_io can read frames back with the same target.
find_package(OpenImageIO REQUIRED GLOBAL)
# Debian's OpenImageIO 2.4 config lists /usr/include/opencv4 (present where the package was
# built) among the target's include directories, and CMake rejects a target with a missing
# include path; keep only the folders that exist.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
        set(kept "")
        foreach(dir IN LISTS dirs)
            if(EXISTS "${dir}")
                list(APPEND kept "${dir}")
            endif()
        endforeach()
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
    endif()
endforeach()
target_link_libraries(reel_renderer PUBLIC reel_sequences
    PRIVATE yaml-cpp OpenImageIO::OpenImageIO Threads::Threads nlohmann_json::nlohmann_json)
target_compile_definitions(reel_renderer PRIVATE REEL_VERSION="${PROJECT_VERSION}")

add_subdirectory(bench)

add_executable(reel
    cli/main.cpp
    cli/bench_command.cpp
    cli/bench_core_commands.cpp
    cli/bench_subcommands.cpp
    cli/bvh_command.cpp
    cli/devices_command.cpp
    cli/info_command.cpp
    cli/render_command.cpp
    cli/stats_command.cpp)
reel_target_defaults(reel)
target_compile_definitions(reel PRIVATE REEL_VERSION="${PROJECT_VERSION}")
target_link_libraries(reel PRIVATE reel_bvh reel_sequences reel_cl CLI11::CLI11
    nlohmann_json::nlohmann_json)
target_link_libraries(reel PRIVATE reel_renderer reel_bench)

# The build benchmarks alone, for a GPU machine without packages: no OpenImageIO, yaml-cpp or
# renderer; with -DREEL_WITH_EMBREE=OFF no Embree/TBB either. libstdc++ and libgcc are linked
# statically so the binary does not depend on the target's C++ runtime
# (tests/gpu/bench-on-device.sh).
add_executable(reel-bench-gpu cli/bench_gpu_main.cpp cli/bench_core_commands.cpp)
reel_target_defaults(reel-bench-gpu)
target_link_libraries(reel-bench-gpu PRIVATE reel_bench_core CLI11::CLI11)
target_link_options(reel-bench-gpu PRIVATE -static-libstdc++ -static-libgcc)
