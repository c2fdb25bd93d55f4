reel_add_test_binary(reel_sequences_tests
    SOURCES
        builtin_meshes_test.cpp
        encoded_image_test.cpp
        frame_pattern_test.cpp
        gltf_accessor_test.cpp
        gltf_animation_test.cpp
        gltf_geometry_test.cpp
        gltf_keyframes_test.cpp
        gltf_mesh_test.cpp
        gltf_scene_test.cpp
        hard_case_clips_test.cpp
        obj_mesh_test.cpp
        obj_sequence_test.cpp
        procedural_meshes_test.cpp
        sequence_test.cpp
    LIBS reel_sequences
    LABELS sequences)
