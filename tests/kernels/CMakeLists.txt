# Every OpenCL program variant the host emits, compiled offline by clang for NVIDIA (PTX) and
# AMD (gfx90a LLVM IR). clang is the Debian package the sanitizer build installs; without it
# the tests skip with a line saying so.
find_program(REEL_OFFLINE_CLANG_PATH NAMES clang clang-14)
if(NOT REEL_OFFLINE_CLANG_PATH)
    set(REEL_OFFLINE_CLANG_PATH "")
endif()
reel_add_test_binary(reel_kernels_offline_tests
    SOURCES offline_compile_test.cpp
    LIBS reel_trace
    LABELS kernels)
target_compile_definitions(reel_kernels_offline_tests PRIVATE
    REEL_OFFLINE_CLANG="${REEL_OFFLINE_CLANG_PATH}")
# About a minute of clang processes and nothing of reel's own C++ for the sanitizers to see:
# the sanitizer pass skips it with the slow end-to-end tests.
set_property(DIRECTORY PROPERTY LABELS e2e)
