#pragma once
// FrameScene (glm, std::vector) to the shared device structs of kernels/shared/trace_types.h,
// and the per-frame feature set that selects the trace program's -D switches ("model only
// what a scene needs"). The only place where glm meets the kernels' types.

#include <cstddef>
#include <string>
#include <vector>

#include "kernels/host/device_choice.h"
#include "kernels/shared/trace_types.h"
#include "renderer/util/render_settings.h"
#include "sequences/frame_scene.h"

namespace reel {

// How the trace kernels (whitted.cl, cast.cl) give pixels to work-items. Both give the same
// image and the same hits, bit for bit.
//  tiles: one pixel per work-item, one REEL_TRACE_TILE^2 tile per work-group, so that on a
//         GPU neighbouring rays of a group share nodes.
//  spans: REEL_PIXEL_SPAN adjacent pixels of a row per work-item, their primary rays set up
//         together in float8 (kernels/trace/camera_ray.h). On a CPU device a primary ray's
//         set-up (divisions and a square root) costs as much as a short traversal; eight
//         rays share it. The default on PoCL (default_pixel_mapping, below).
enum class PixelMapping { tiles, spans };

// What a frame's shading uses; each flag is one -D switch of kernels/trace/whitted.cl.
struct TraceFeatures {
    bool normals = false;      // REEL_HAS_NORMALS: FrameScene::normals is present
    bool textures = false;     // REEL_HAS_TEXTURES: a material has a texture and there are UVs
    bool mirror = false;       // REEL_HAS_MIRROR: a material has mirror > 0
    bool refraction = false;   // REEL_HAS_REFRACTION: a material has transmission > 0
    bool specular = false;     // REEL_HAS_SPECULAR: a material has specular > 0
    bool emission = false;     // REEL_HAS_EMISSION: a material emits
    bool point = false;        // REEL_HAS_POINT: a point light
    bool spot = false;         // REEL_HAS_SPOT: a spot light
    bool directional = false;  // REEL_HAS_DIRECTIONAL: a directional light
};

// Every feature flag with its -D switch and its name in `reel info`, in the fixed order the
// defines string uses. trace_defines(), `reel info` and feature merging all walk this table.
struct TraceFeatureSwitch {
    bool TraceFeatures::*flag;
    const char* define;  // "REEL_HAS_NORMALS"
    const char* name;    // "normals"
};
inline constexpr TraceFeatureSwitch kTraceFeatureSwitches[] = {
    {&TraceFeatures::normals, "REEL_HAS_NORMALS", "normals"},
    {&TraceFeatures::textures, "REEL_HAS_TEXTURES", "textures"},
    {&TraceFeatures::mirror, "REEL_HAS_MIRROR", "mirror"},
    {&TraceFeatures::refraction, "REEL_HAS_REFRACTION", "refraction"},
    {&TraceFeatures::specular, "REEL_HAS_SPECULAR", "specular"},
    {&TraceFeatures::emission, "REEL_HAS_EMISSION", "emission"},
    {&TraceFeatures::point, "REEL_HAS_POINT", "point lights"},
    {&TraceFeatures::spot, "REEL_HAS_SPOT", "spot lights"},
    {&TraceFeatures::directional, "REEL_HAS_DIRECTIONAL", "directional lights"},
};

// Checks the scene's arrays against each other (one material id per triangle, ids in range,
// 3 normals/UVs per triangle when present, texture sizes); throws Error naming the problem.
void validate_scene(const FrameScene& scene);
// Only what shading reads (materials' texture indices, textures), for frames whose geometry
// arrays live on the device (Sequence::evaluate_posed).
void validate_shading(const FrameScene& scene);

TraceFeatures scene_features(const FrameScene& scene);
// For geometry that lives on the device: whether it has vertex normals and UVs.
TraceFeatures scene_features(const FrameScene& scene, bool normals, bool uvs);

// "-D REEL_HAS_NORMALS -D REEL_HAS_MIRROR ... -D REEL_RAY_STACK=7" (fixed order, so that equal
// feature sets give equal strings: the string is the program-cache key). REEL_RAY_STACK
// (max_depth + 1) only appears when the frame has mirrors or dielectrics.
std::string trace_defines(const TraceFeatures& features, int max_depth);

// The stratified grid for `spp` samples: samples_y = the largest divisor of spp not above
// sqrt(spp), samples_x = spp / samples_y (2 -> 2x1, 4 -> 2x2, 6 -> 3x2, 8 -> 4x2, 7 -> 7x1).
struct SampleGrid {
    int x = 1, y = 1;
};
SampleGrid sample_grid(int spp);

// Throws Error unless width, height, spp >= 1 and 0 <= max_depth <= kMaxTraceDepth.
constexpr int kMaxTraceDepth = 64;
void validate_render_settings(const RenderSettings& settings);

// One record per scene material (a default material when the scene has none). texture is -1
// unless `textures` (the frame uses textures).
std::vector<TraceMaterial> to_trace_materials(const FrameScene& scene, bool textures);
std::vector<TraceLight> to_trace_lights(const FrameScene& scene);

struct TraceTextures {
    std::vector<TextureInfo> infos;
    std::vector<f32x4> texels;  // every texture's RGBA, concatenated
};
TraceTextures to_trace_textures(const FrameScene& scene);

// Camera basis per the model in renderer/trace/tracer.h; throws Error for a degenerate camera
// (position == look_at, non-finite values, fov_y outside (0, 180)).
TraceParams to_trace_params(const Camera& camera, const RenderSettings& settings, int light_count,
                            int triangle_count);

// Spans on PoCL, tiles elsewhere (PixelMapping, above): spans pay where a group's
// work-items run one after another, as on PoCL. llvmpipe (rusticl) runs them side by side in
// SIMD lanes as a GPU does, and renders spans wrongly (kernels/NOTES.md).
PixelMapping default_pixel_mapping(const DeviceDescription& device);

// REEL_PIXEL_MAPPING=tiles|spans (`value`, null when unset) overrides the default, to run
// either variant on one device (tests/opencl_impls runs both under Oclgrind). Throws Error
// naming the variable for anything else.
PixelMapping pixel_mapping_for(const DeviceDescription& device, const char* value);

// pixel_mapping_for() with this process's REEL_PIXEL_MAPPING: what the trace kernels (the
// tracer's and the bench cast's) use.
PixelMapping pixel_mapping_from_environment(const DeviceDescription& device);

// The -D switch both trace kernels take for `mapping`, with a leading space ("" for tiles).
std::string pixel_mapping_defines(PixelMapping mapping);

// Global work size of the trace kernels (whitted.cl, cast.cl) for `params`: tiles, one
// work-group of REEL_TRACE_WG work-items per REEL_TRACE_TILE^2 tile, partial tiles at the edges
// included; spans, one work-item per REEL_PIXEL_SPAN pixels of a row (a partial span at the
// right edge), rounded up to whole work-groups of REEL_TRACE_WG.
std::size_t trace_work_items(const TraceParams& params, PixelMapping mapping);

}  // namespace reel
