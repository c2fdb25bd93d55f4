# Numerical hard cases as rendered scenes (tests/renderer's fixtures build the scenes and
# render them on the OpenCL device: PoCL here).
reel_add_test_binary(reel_hard_case_tests
    SOURCES hard_cases_test.cpp ${PROJECT_SOURCE_DIR}/tests/renderer/renderer_fixtures.cpp
    LIBS reel_renderer
    LABELS hard_cases)
