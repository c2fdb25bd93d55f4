# renderer/compare/: measures, thresholds, frame files, folder comparison, difference images,
# on images made in the test (no device).
reel_add_test_binary(reel_compare_tests
    SOURCES compare_test.cpp
    LIBS reel_compare
    LABELS compare)
