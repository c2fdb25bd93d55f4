# renderer/golden/: record and check a user's goldens in process (renders a tiny demo clip on
# the OpenCL device, PoCL here). The binary is not reel_golden_tests: that name is reel's own
# golden suite in tests/golden/, which runs on the same comparison code.
reel_add_test_binary(reel_golden_workflow_tests
    SOURCES golden_workflow_test.cpp
    LIBS reel_golden
    LABELS golden_workflow)
