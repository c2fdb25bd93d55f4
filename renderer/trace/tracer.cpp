#include "renderer/trace/tracer.h"

#include <algorithm>
#include <chrono>

#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"
#include "kernels/shared/trace_types.h"
#include "renderer/trace/scene_upload.h"

namespace reel {
namespace {

constexpr const char* kProgram = "trace/whitted.cl";
constexpr const char* kCountProgram = "trace/count_rays.cl";

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "normals upload as packed floats");
static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "UVs upload as packed floats");

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

Tracer::Tracer(ClContext& cl)
    : cl_(cl),
      placeholder_(cl.buffer(16, CL_MEM_READ_ONLY)),
      whitted_(cl, kProgram, "whitted"),
      count_rays_(cl.kernel(kCountProgram, "count_rays")),
      totals_(cl.buffer(REEL_COUNTER_COUNT * sizeof(cl_ulong))),
      layout_(cl),
      mapping_(pixel_mapping_from_environment(cl.device_description())) {}

const cl::Buffer& Tracer::upload(GrowingBuffer& b, const void* data, std::size_t bytes,
                                 const char* what) {
    upload_bytes_ += bytes;
    return b.upload(cl_, data, bytes, what);
}

Image Tracer::render(const FrameScene& scene, const cl::Buffer& triangles, const DeviceBvh& bvh,
                     const Camera& camera, const RenderSettings& settings, TraceStats* stats) {
    validate_scene(scene);
    const TraceFeatures features = scene_features(scene);
    const auto upload_start = std::chrono::steady_clock::now();
    upload_bytes_ = 0;
    DeviceGeometry geometry;
    geometry.triangles = triangles;
    geometry.count = static_cast<int>(scene.triangles.size());
    geometry.material_ids =
        upload(material_ids_, scene.material_ids.data(),
               scene.material_ids.size() * sizeof(std::uint32_t), "material ids");
    // Attributes the frame does not use are neither allocated nor uploaded.
    if (features.normals) {
        geometry.normals = upload(normals_, scene.normals.data(),
                                  scene.normals.size() * sizeof(glm::vec3), "normals");
        geometry.has_normals = true;
        attribute_bytes_.normals = normals_.capacity();
    }
    if (features.textures) {
        geometry.uvs = upload(uvs_, scene.uvs.data(), scene.uvs.size() * sizeof(glm::vec2), "uvs");
        geometry.has_uvs = true;
        attribute_bytes_.uvs = uvs_.capacity();
    }
    const double upload_ms = ms_since(upload_start);
    const std::size_t attribute_bytes = upload_bytes_;
    Image image = render(scene, geometry, bvh, camera, settings, stats);
    if (stats) {
        stats->upload_ms += upload_ms;
        stats->upload_bytes += attribute_bytes;
    }
    return image;
}

Image Tracer::render(const FrameScene& scene, const DeviceGeometry& geometry, const DeviceBvh& bvh,
                     const Camera& camera, const RenderSettings& settings, TraceStats* stats) {
    validate_render_settings(settings);
    validate_shading(scene);
    const int n = geometry.count;
    if (bvh.triangles != n)
        throw Error("tracer: the BVH holds " + std::to_string(bvh.triangles) +
                    " triangles, the scene " + std::to_string(n));
    const TraceFeatures features = scene_features(scene, geometry.has_normals, geometry.has_uvs);
    defines_ = trace_defines(features, settings.max_depth) + pixel_mapping_defines(mapping_) +
               (count_work_ ? " -D REEL_COUNT_WORK" : "");
    cl::Kernel& kernel = whitted_.get(defines_);

    const auto upload_start = std::chrono::steady_clock::now();
    upload_bytes_ = 0;
    const std::vector<TraceMaterial> materials = to_trace_materials(scene, features.textures);
    const std::vector<TraceLight> lights = to_trace_lights(scene);
    const TraceParams params =
        to_trace_params(camera, settings, static_cast<int>(lights.size()), n);
    const cl::Buffer& mats =
        upload(materials_, materials.data(), materials.size() * sizeof(TraceMaterial), "materials");
    const cl::Buffer& lts =
        upload(lights_, lights.data(), lights.size() * sizeof(TraceLight), "lights");
    const cl::Buffer* normals = geometry.has_normals ? &geometry.normals : &placeholder_;
    const cl::Buffer *uvs = &placeholder_, *infos = &placeholder_, *texels = &placeholder_;
    if (features.textures) {
        if (scene.textures != uploaded_textures_) {
            const TraceTextures tex = to_trace_textures(scene);
            upload(texture_infos_, tex.infos.data(), tex.infos.size() * sizeof(TextureInfo),
                   "texture infos");
            upload(texels_, tex.texels.data(), tex.texels.size() * sizeof(f32x4), "texels");
            uploaded_textures_ = scene.textures;
            attribute_bytes_.texture_infos = texture_infos_.capacity();
            attribute_bytes_.texels = texels_.capacity();
        }
        uvs = &geometry.uvs;
        infos = &texture_infos_.buffer();
        texels = &texels_.buffer();
    }
    const double upload_ms = ms_since(upload_start);

    const std::size_t pixels = static_cast<std::size_t>(settings.width) * settings.height;
    const cl::Buffer& image = image_.reserve(cl_, pixels * sizeof(f32x4));
    const std::size_t items = trace_work_items(params, mapping_);
    const cl::Buffer& counts = counts_.reserve(cl_, items * REEL_COUNTER_LANES * sizeof(cl_uint));
    // An empty scene still binds valid buffers; the kernel never reads them (triangle_count 0).
    const bool empty = n == 0;
    const cl::Buffer* nodes = &placeholder_;
    double layout_ms = 0;
    if (!empty) {
        nodes = &layout_.convert(bvh).nodes;
        layout_ms = layout_.last_ms();
    }
    const cl::Buffer& binary = empty ? placeholder_ : bvh.nodes;
    bind_kernel_args(cl_, kernel, global<const Triangle>(empty ? placeholder_ : geometry.triangles),
                     global<const WideNode>(*nodes), global<const BvhNode>(binary),
                     global<const cl_int>(empty ? placeholder_ : bvh.tri_indices),
                     global<const cl_uint>(empty ? placeholder_ : geometry.material_ids),
                     global<const TraceMaterial>(mats), global<const TraceLight>(lts),
                     global<const cl_float>(*normals), global<const cl_float>(*uvs),
                     global<const TextureInfo>(*infos), global<const cl_float4>(*texels), params,
                     global<cl_float4>(image), global<cl_uint8>(counts));
    const cl::Event trace_event = launch_kernel(cl_.queue(), kernel, items, REEL_TRACE_WG);
    bind_kernel_args(cl_, count_rays_, global<const cl_uint>(counts), static_cast<cl_int>(items),
                     global<cl_ulong>(totals_));
    const cl::Event count_event =
        launch_kernel(cl_.queue(), count_rays_, REEL_TRACE_WG, REEL_TRACE_WG);

    Image out;
    out.width = settings.width;
    out.height = settings.height;
    out.rgba.resize(pixels * 4);
    check_cl(
        cl_.queue().enqueueReadBuffer(image, CL_TRUE, 0, pixels * sizeof(f32x4), out.rgba.data()),
        "clEnqueueReadBuffer(image)");
    cl_ulong totals[REEL_COUNTER_COUNT] = {};
    check_cl(cl_.queue().enqueueReadBuffer(totals_, CL_TRUE, 0, sizeof totals, totals),
             "clEnqueueReadBuffer(ray counts)");
    if (totals[REEL_COUNTER_OVERFLOW] != 0)
        throw InternalError("tracer: traversal or ray stack overflow in " +
                            std::to_string(totals[REEL_COUNTER_OVERFLOW]) +
                            " pixels (BVH deeper than the depth cap?)");
    if (stats) {
        stats->trace_ms = layout_ms + event_ms(trace_event) + event_ms(count_event);
        stats->layout_ms = layout_ms;
        stats->upload_ms = upload_ms;
        stats->upload_bytes = upload_bytes_;
        stats->primary_rays = static_cast<long long>(totals[REEL_COUNTER_PRIMARY]);
        stats->shadow_rays = static_cast<long long>(totals[REEL_COUNTER_SHADOW]);
        stats->secondary_rays = static_cast<long long>(totals[REEL_COUNTER_SECONDARY]);
        stats->node_visits = static_cast<long long>(totals[REEL_COUNTER_NODE_VISITS]);
        stats->triangle_tests = static_cast<long long>(totals[REEL_COUNTER_TRIANGLE_TESTS]);
    }
    return out;
}

}  // namespace reel
