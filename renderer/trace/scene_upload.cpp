#include "renderer/trace/scene_upload.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "kernels/host/error.h"

namespace reel {
namespace {

bool positive(const glm::vec3& v) { return v.x > 0.0f || v.y > 0.0f || v.z > 0.0f; }

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool material_has_texture(const FrameScene& scene, const Material& m) {
    return m.base_color_texture >= 0 &&
           m.base_color_texture < static_cast<int>(scene.textures.size());
}

}  // namespace

void validate_scene(const FrameScene& scene) {
    const std::size_t n = scene.triangles.size();
    if (scene.material_ids.size() != n)
        throw Error("scene: " + std::to_string(scene.material_ids.size()) + " material ids for " +
                    std::to_string(n) + " triangles");
    const std::size_t materials = scene.materials.empty() ? 1 : scene.materials.size();
    for (std::size_t i = 0; i < n; ++i)
        if (scene.material_ids[i] >= materials)
            throw Error("scene: triangle " + std::to_string(i) + " uses material " +
                        std::to_string(scene.material_ids[i]) + " of " + std::to_string(materials));
    if (!scene.normals.empty() && scene.normals.size() != 3 * n)
        throw Error("scene: " + std::to_string(scene.normals.size()) + " vertex normals for " +
                    std::to_string(n) + " triangles (need 3 each)");
    if (!scene.uvs.empty() && scene.uvs.size() != 3 * n)
        throw Error("scene: " + std::to_string(scene.uvs.size()) + " UVs for " + std::to_string(n) +
                    " triangles (need 3 each)");
    validate_shading(scene);
}

void validate_shading(const FrameScene& scene) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const int t = scene.materials[i].base_color_texture;
        if (t >= static_cast<int>(scene.textures.size()))
            throw Error("scene: material " + std::to_string(i) + " uses texture " +
                        std::to_string(t) + " of " + std::to_string(scene.textures.size()));
    }
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        if (!scene.textures[i]) throw Error("scene: texture " + std::to_string(i) + " is null");
        const Texture& t = *scene.textures[i];
        if (t.width <= 0 || t.height <= 0 ||
            t.rgba.size() != 4 * static_cast<std::size_t>(t.width) * t.height)
            throw Error("scene: texture " + std::to_string(i) + " is " + std::to_string(t.width) +
                        "x" + std::to_string(t.height) + " with " + std::to_string(t.rgba.size()) +
                        " floats");
    }
}

TraceFeatures scene_features(const FrameScene& scene) {
    return scene_features(scene, !scene.normals.empty(), !scene.uvs.empty());
}

TraceFeatures scene_features(const FrameScene& scene, bool normals, bool uvs) {
    TraceFeatures f;
    f.normals = normals;
    for (const Material& m : scene.materials) {
        f.textures |= uvs && material_has_texture(scene, m);
        f.mirror |= m.mirror > 0.0f;
        f.refraction |= m.transmission > 0.0f;
        f.specular |= m.specular > 0.0f;
        f.emission |= positive(m.emission);
    }
    for (const Light& l : scene.lights) {
        f.point |= l.type == LightType::point;
        f.spot |= l.type == LightType::spot;
        f.directional |= l.type == LightType::directional;
    }
    return f;
}

std::string trace_defines(const TraceFeatures& f, int max_depth) {
    std::string d;
    auto add = [&](bool on, const char* name) {
        if (!on) return;
        if (!d.empty()) d += ' ';
        d += "-D ";
        d += name;
    };
    for (const TraceFeatureSwitch& s : kTraceFeatureSwitches) add(f.*s.flag, s.define);
    if (f.mirror || f.refraction)
        add(true, ("REEL_RAY_STACK=" + std::to_string(max_depth + 1)).c_str());
    return d;
}

SampleGrid sample_grid(int spp) {
    SampleGrid g;
    for (int y = 1; y * y <= spp; ++y)
        if (spp % y == 0) g.y = y;
    g.x = spp / g.y;
    return g;
}

void validate_render_settings(const RenderSettings& s) {
    if (s.width < 1 || s.height < 1)
        throw Error("render: image size " + std::to_string(s.width) + "x" +
                    std::to_string(s.height) + " must be at least 1x1");
    if (s.spp < 1)
        throw Error("render: image.spp must be at least 1 (got " + std::to_string(s.spp) + ")");
    if (s.max_depth < 0 || s.max_depth > kMaxTraceDepth)
        throw Error("render: render.max_depth must be 0.." + std::to_string(kMaxTraceDepth) +
                    " (got " + std::to_string(s.max_depth) + ")");
    if (!finite(s.background) || !std::isfinite(s.ambient))
        throw Error("render: background and ambient must be finite");
}

std::vector<TraceMaterial> to_trace_materials(const FrameScene& scene, bool textures) {
    const std::vector<Material> fallback(1);
    const std::vector<Material>& materials = scene.materials.empty() ? fallback : scene.materials;
    std::vector<TraceMaterial> out;
    out.reserve(materials.size());
    for (const Material& m : materials) {
        TraceMaterial t{};
        t.base_r = m.base_color.r;
        t.base_g = m.base_color.g;
        t.base_b = m.base_color.b;
        t.texture = textures && material_has_texture(scene, m) ? m.base_color_texture : -1;
        t.emission_r = m.emission.r;
        t.emission_g = m.emission.g;
        t.emission_b = m.emission.b;
        t.specular = m.specular;
        t.shininess = m.shininess;
        t.mirror = m.mirror;
        t.transmission = m.transmission;
        t.ior = m.ior;
        out.push_back(t);
    }
    return out;
}

std::vector<TraceLight> to_trace_lights(const FrameScene& scene) {
    std::vector<TraceLight> out;
    out.reserve(scene.lights.size());
    for (const Light& l : scene.lights) {
        TraceLight t{};
        t.pos_x = l.position.x;
        t.pos_y = l.position.y;
        t.pos_z = l.position.z;
        t.type = l.type == LightType::point  ? REEL_LIGHT_POINT
                 : l.type == LightType::spot ? REEL_LIGHT_SPOT
                                             : REEL_LIGHT_DIRECTIONAL;
        // A zero or broken direction would put NaN into every pixel: reject it.
        const glm::vec3 dir = l.direction;
        const float len = glm::length(dir);
        if (l.type != LightType::point && !(len > 0.0f && std::isfinite(len)))
            throw Error("scene: light direction must be a non-zero finite vector");
        const glm::vec3 unit = l.type == LightType::point ? glm::vec3(0, -1, 0) : dir / len;
        t.dir_x = unit.x;
        t.dir_y = unit.y;
        t.dir_z = unit.z;
        t.intensity = l.intensity;
        t.color_r = l.color.r;
        t.color_g = l.color.g;
        t.color_b = l.color.b;
        t.cos_outer = std::cos(l.outer_cone);
        t.cos_inner = std::cos(l.inner_cone);
        out.push_back(t);
    }
    return out;
}

TraceTextures to_trace_textures(const FrameScene& scene) {
    TraceTextures out;
    std::size_t texels = 0;
    for (const TexturePtr& t : scene.textures) texels += t->rgba.size() / 4;
    out.texels.reserve(texels);
    for (const TexturePtr& texture : scene.textures) {
        const Texture& t = *texture;
        TextureInfo info{};
        info.width = t.width;
        info.height = t.height;
        info.first_texel = static_cast<i32>(out.texels.size());
        info.flags =
            (t.repeat_s ? REEL_TEXTURE_REPEAT_S : 0u) | (t.repeat_t ? REEL_TEXTURE_REPEAT_T : 0u);
        out.infos.push_back(info);
        for (std::size_t i = 0; i + 3 < t.rgba.size(); i += 4)
            out.texels.push_back({t.rgba[i], t.rgba[i + 1], t.rgba[i + 2], t.rgba[i + 3]});
    }
    return out;
}

TraceParams to_trace_params(const Camera& camera, const RenderSettings& settings, int light_count,
                            int triangle_count) {
    const glm::dvec3 eye(camera.position), target(camera.look_at), up_hint(camera.up);
    const glm::dvec3 view = target - eye;
    const double view_len = glm::length(view);
    if (!(view_len > 0.0) || !std::isfinite(view_len) || !std::isfinite(glm::length(up_hint)))
        throw Error("camera: position and look_at must be finite and distinct");
    if (!(camera.fov_y > 0.0f && camera.fov_y < 180.0f))
        throw Error("camera: fov_y must be in (0, 180) degrees (got " +
                    std::to_string(camera.fov_y) + ")");
    const glm::dvec3 forward = view / view_len;
    glm::dvec3 right = glm::cross(forward, up_hint);
    if (!(glm::length(right) > 1e-9 * glm::length(up_hint))) {
        const glm::dvec3 world_up =
            std::abs(forward.y) < 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
        right = glm::cross(forward, world_up);
    }
    right = glm::normalize(right);
    const glm::dvec3 image_up = glm::cross(right, forward);
    const double tan_half = std::tan(camera.fov_y * std::numbers::pi / 360.0);
    const double aspect =
        camera.aspect.value_or(static_cast<float>(settings.width) / settings.height);
    if (!(aspect > 0.0) || !std::isfinite(aspect))
        throw Error("camera: aspect must be positive and finite");
    const glm::dvec3 r = right * (aspect * tan_half), u = image_up * tan_half;
    const SampleGrid grid = sample_grid(settings.spp);

    TraceParams p{};
    p.eye_x = camera.position.x;
    p.eye_y = camera.position.y;
    p.eye_z = camera.position.z;
    p.width = settings.width;
    p.height = settings.height;
    p.right_x = static_cast<float>(r.x);
    p.right_y = static_cast<float>(r.y);
    p.right_z = static_cast<float>(r.z);
    p.up_x = static_cast<float>(u.x);
    p.up_y = static_cast<float>(u.y);
    p.up_z = static_cast<float>(u.z);
    p.forward_x = static_cast<float>(forward.x);
    p.forward_y = static_cast<float>(forward.y);
    p.forward_z = static_cast<float>(forward.z);
    p.samples_x = grid.x;
    p.samples_y = grid.y;
    p.background_r = settings.background.r;
    p.background_g = settings.background.g;
    p.background_b = settings.background.b;
    p.ambient = settings.ambient;
    p.max_depth = settings.max_depth;
    p.light_count = light_count;
    p.tiles_x = (settings.width + REEL_TRACE_TILE - 1) / REEL_TRACE_TILE;
    p.triangle_count = triangle_count;
    return p;
}

PixelMapping default_pixel_mapping(const DeviceDescription& device) {
    return implementation_of(device) == ClImplementation::pocl ? PixelMapping::spans
                                                               : PixelMapping::tiles;
}

PixelMapping pixel_mapping_for(const DeviceDescription& device, const char* value) {
    if (value == nullptr) return default_pixel_mapping(device);
    const std::string v(value);
    if (v == "tiles") return PixelMapping::tiles;
    if (v == "spans") return PixelMapping::spans;
    throw Error("REEL_PIXEL_MAPPING must be tiles or spans (got '" + v + "')");
}

PixelMapping pixel_mapping_from_environment(const DeviceDescription& device) {
    return pixel_mapping_for(device, std::getenv("REEL_PIXEL_MAPPING"));
}

std::string pixel_mapping_defines(PixelMapping mapping) {
    return mapping == PixelMapping::spans ? " -D REEL_PIXEL_SPANS" : "";
}

std::size_t trace_work_items(const TraceParams& params, PixelMapping mapping) {
    if (mapping == PixelMapping::spans) {
        const std::size_t spans_x = (params.width + REEL_PIXEL_SPAN - 1) / REEL_PIXEL_SPAN;
        const std::size_t items = spans_x * static_cast<std::size_t>(params.height);
        return (items + REEL_TRACE_WG - 1) / REEL_TRACE_WG * REEL_TRACE_WG;
    }
    const int tiles_y = (params.height + REEL_TRACE_TILE - 1) / REEL_TRACE_TILE;
    return static_cast<std::size_t>(params.tiles_x) * tiles_y * REEL_TRACE_WG;
}

}  // namespace reel
