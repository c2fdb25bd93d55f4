reel_add_test_binary(reel_cl_tests
    SOURCES device_choice_test.cpp kernel_source_test.cpp context_test.cpp
    LIBS reel_cl
    LABELS cl)
