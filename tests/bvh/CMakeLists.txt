# Reference builders (sweep, embree), validation and tree metrics.
set(reel_bvh_reference_test_sources validate_test.cpp sweep_builder_test.cpp tree_stats_test.cpp
    tree_hash_test.cpp)
if(REEL_WITH_EMBREE)
    list(APPEND reel_bvh_reference_test_sources embree_builder_test.cpp)
endif()
reel_add_test_binary(reel_bvh_reference_tests
    SOURCES ${reel_bvh_reference_test_sources}
    LIBS reel_bvh
    LABELS bvh)

# The device builder against binned-cpu (byte for byte) and validate(), on PoCL.
reel_add_test_binary(reel_bvh_device_tests
    SOURCES builder_adapters_test.cpp device_builder_test.cpp kernel_args_test.cpp
        lbvh_builder_test.cpp
    LIBS reel_bvh
    LABELS bvh)

# Every builder on every test mesh (needs the mesh loaders).
reel_add_test_binary(reel_bvh_builders_tests
    SOURCES builders_test.cpp
    LIBS reel_bvh reel_sequences
    LABELS bvh)
