# Numerical hard cases as rendered scenes (the renderer fixtures of tests/support build the
# scenes and render them on the OpenCL device: PoCL here).
reel_add_test_binary(reel_hard_case_tests
    SOURCES hard_cases_test.cpp
    LIBS reel_renderer_fixtures reel_trace
    LABELS hard_cases)
