# The host-side OpenCL runtime: device choice, the embedded sources and #include expansion,
# the context, its program cache and buffers, when PoCL's workers are pinned.
reel_add_test_binary(reel_kernels_host_tests
    SOURCES device_choice_test.cpp kernel_source_test.cpp context_test.cpp pocl_affinity_test.cpp
    LIBS reel_cl
    LABELS kernels)
