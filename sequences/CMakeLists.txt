# reel_sequences: the inputs of a frame. Loading (OBJ via tinyobjloader, glTF via tinygltf) is
# kept apart from evaluating geometry, so animation can evaluate one loaded file at many times.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(glm REQUIRED)

add_library(reel_sequences STATIC
    builtin_meshes.cpp
    encoded_image.cpp
    frame_pattern.cpp
    gltf_accessor.cpp
    gltf_animation.cpp
    gltf_camera.cpp
    gltf_extensions.cpp
    gltf_geometry.cpp
    gltf_keyframes.cpp
    gltf_lights.cpp
    gltf_materials.cpp
    gltf_mesh.cpp
    gltf_node_tree.cpp
    gltf_primitive.cpp
    gltf_rig.cpp
    gltf_scene.cpp
    gltf_sequence.cpp
    gltf_skin.cpp
    hard_case_clips.cpp
    mesh_input.cpp
    obj_mesh.cpp
    obj_sequence.cpp
    procedural_clips.cpp
    procedural_meshes.cpp
    sequence.cpp)
reel_target_defaults(reel_sequences)
# tiny_gltf.h includes stb_image.h, which Debian's libstb-dev puts in <include>/stb. Third-party
# headers come in as SYSTEM includes so reel's warning flags do not apply to them.
find_path(REEL_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
target_include_directories(reel_sequences SYSTEM PRIVATE ${REEL_STB_INCLUDE_DIR})
# encoded_image.cpp calls stb_image itself (the header check before a texture is decoded).
find_library(REEL_STB_LIBRARY stb REQUIRED)
# glm appears in the public headers (gltf_mesh.h, gltf_accessor.h).
target_link_libraries(reel_sequences
    PUBLIC glm::glm
    PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader Threads::Threads ${REEL_STB_LIBRARY})
