find_package(GTest REQUIRED)
include(GoogleTest)

# Test data lives beside the repository (../shared/data), never copied into it. Without it
# test discovery would abort on the first missing file, so say so once, at configure time.
set(REEL_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")
if(NOT IS_DIRECTORY "${REEL_SHARED_DATA_DIR}")
    message(FATAL_ERROR "the tests read their assets from ${REEL_SHARED_DATA_DIR}, which does "
                        "not exist: clone reel beside shared/, or configure with "
                        "-DREEL_BUILD_TESTS=OFF")
endif()

# reel_add_test_binary(name sources... LIBS libs...): one GoogleTest binary per folder,
# each test discovered as its own CTest entry. DISCOVERY_MODE PRE_TEST so building does not
# run the binaries (which would start PoCL at build time).
function(reel_add_test_binary name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    reel_target_defaults(${name})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        REEL_SHARED_DATA_DIR="${REEL_SHARED_DATA_DIR}"
        REEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
        PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(cl)
add_subdirectory(bvh)
add_subdirectory(sequences)
add_subdirectory(cli)
add_subdirectory(renderer)
add_subdirectory(render_io)
add_subdirectory(bench)
add_subdirectory(batch)
add_subdirectory(golden)
add_subdirectory(hard_cases)
add_subdirectory(fuzz)
