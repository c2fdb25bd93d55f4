# Fuzzing the loaders and the job parser. fuzz_entries.cpp holds the entry points; the
# regression test replays every crash found so far (regressions/) in the normal build, and
# with REEL_FUZZ=ON (clang only, in a separate build directory: .ci/fuzz) the three libFuzzer
# targets are built as well:
#     cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DREEL_FUZZ=ON \
#           -DREEL_SANITIZE=address,undefined
#     cmake --build build-fuzz --target reel_obj_fuzzer reel_gltf_fuzzer reel_job_fuzzer
add_library(reel_fuzz_entries STATIC fuzz_entries.cpp)
reel_target_defaults(reel_fuzz_entries)
target_link_libraries(reel_fuzz_entries PUBLIC reel_job)

reel_add_test_binary(reel_fuzz_regression_tests
    SOURCES fuzz_regression_test.cpp
    LIBS reel_fuzz_entries
    LABELS fuzz)

if(REEL_FUZZ)
    foreach(target obj gltf job)
        add_executable(reel_${target}_fuzzer ${target}_fuzzer.cpp)
        reel_target_defaults(reel_${target}_fuzzer)
        target_link_libraries(reel_${target}_fuzzer PRIVATE reel_fuzz_entries)
        target_link_options(reel_${target}_fuzzer PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()
