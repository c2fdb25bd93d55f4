#pragma once
// One evaluated frame: everything the renderer needs, with no trace of where it came from
// (glTF, OBJ sequence or a procedural clip). Attributes a scene does not have stay empty, and
// the renderer then neither allocates nor uploads them ("model only what a scene needs").

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

struct Material {
    std::string name;
    glm::vec3 base_color{0.8f};   // linear RGB albedo (Lambert)
    int base_color_texture = -1;  // index into FrameScene::textures, or -1
    float specular = 0.0f;        // Blinn-Phong highlight weight (0 = none)
    float shininess = 32.0f;      // Blinn-Phong exponent
    float mirror = 0.0f;          // perfect mirror reflection weight (glTF metallicFactor)
    float transmission = 0.0f;    // dielectric weight (KHR_materials_transmission)
    float ior = 1.5f;             // index of refraction (KHR_materials_ior)
    glm::vec3 emission{0.0f};     // emitted radiance, linear RGB
};

enum class LightType { point, spot, directional };

struct Light {
    LightType type = LightType::point;
    glm::vec3 position{0.0f};  // world space (point, spot)
    glm::vec3 direction{0.0f, -1.0f,
                        0.0f};      // world space, the way light travels (spot, directional)
    glm::vec3 color{1.0f};          // linear RGB
    float intensity = 1.0f;         // point/spot: candela (W/sr); directional: lux
    float inner_cone = 0.0f;        // spot: radians, full intensity inside
    float outer_cone = 0.7853982f;  // spot: radians, zero outside
};

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 look_at{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y = 45.0f;          // degrees
    std::optional<float> aspect;  // width / height; from the image size when absent
};

struct Texture {
    int width = 0, height = 0;
    std::vector<float> rgba;                // linear, width * height * 4, row 0 at the top (v = 0)
    bool repeat_s = true, repeat_t = true;  // else clamp to edge
};

// Textures are decoded once when a scene is opened and shared, immutable, by every frame: a
// frame holds pointers, so evaluating a frame never copies texels, and the tracer can tell an
// unchanged texture set from a new one by the pointers alone (it uploads texels once).
using TexturePtr = std::shared_ptr<const Texture>;

// What opening a scene does with a texture whose image cannot be decoded (a corrupt or
// truncated file, a format stb_image does not read): the job's `textures` key. An error by
// default, because a frame drawn without its texture looks plausible and nobody notices.
enum class BrokenTextures {
    error,  // opening the scene is a reel::Error naming the file and the image
    skip,   // one warning per image; materials using it draw with their factors alone
};

struct FrameScene {
    std::vector<Triangle> triangles;          // world space
    std::vector<std::uint32_t> material_ids;  // one per triangle, into materials
    std::vector<glm::vec3> normals;           // 3 per triangle (vertex normals) or empty
    std::vector<glm::vec2> uvs;               // 3 per triangle or empty
    std::vector<Material> materials;          // at least one when there are triangles
    std::vector<Light> lights;
    std::optional<Camera> camera;      // the scene's own camera, if it has one
    std::vector<TexturePtr> textures;  // never null
};

}  // namespace reel
