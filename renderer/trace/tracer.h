#pragma once
// The Whitted integrator's host side: uploads what a frame's shading needs, runs the trace
// kernel over the image on the OpenCL device, and reads the image back.
//
// Camera model (shared by the reference tracer): pinhole at `position` looking at `look_at`;
// forward = normalize(look_at - position), right = normalize(cross(forward, up)), and
// image-up = cross(right, forward). When `up` is parallel to the view direction, world +Y is
// used instead (world +Z when the view itself is vertical). fov_y is the full vertical angle
// in degrees; aspect = camera.aspect or width / height. Pixel (x, y), row 0 at the top, spans
// [x, x+1] x [y, y+1]; its samples sit at the centres of a samples_x x samples_y grid
// (sample_grid(spp)), averaged with equal weights (box filter). Alpha is the fraction of
// primary samples that hit geometry.

#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "bvh/device_bvh.h"
#include "kernels/host/context.h"
#include "kernels/host/growing_buffer.h"
#include "kernels/host/kernel_variants.h"
#include "renderer/trace/scene_upload.h"
#include "renderer/trace/wide_layout.h"
#include "renderer/util/image.h"
#include "renderer/util/render_settings.h"
#include "sequences/frame_scene.h"

namespace reel {

struct TraceStats {
    double trace_ms = 0;           // device time of the trace kernel(s), from profiling events,
                                   // layout_ms included
    double layout_ms = 0;          // device time of the trace-time layout (WideLayout)
    double upload_ms = 0;          // host wall time spent uploading attributes
    std::size_t upload_bytes = 0;  // host->device bytes of this frame's attributes and shading
    long long primary_rays = 0, shadow_rays = 0, secondary_rays = 0;
    // Counted work, all rays together: wide nodes fetched and ray/triangle tests. Only a
    // tracer with set_work_counting(true) counts them; 0 otherwise.
    long long node_visits = 0, triangle_tests = 0;
    long long rays() const { return primary_rays + shadow_rays + secondary_rays; }
};

// Device bytes currently allocated for the optional per-triangle attributes (0 = never
// allocated: the scenes rendered so far did not need them).
struct TraceAttributeBytes {
    std::size_t normals = 0, uvs = 0, texture_infos = 0, texels = 0;
};

// A frame's geometry on the device, as the trace kernel reads it: the triangle soup (the
// builder's input), one material id per triangle and, when the frame has them, 3 vertex
// normals (9 floats) and 3 UVs (6 floats) per triangle.
struct DeviceGeometry {
    cl::Buffer triangles, material_ids;
    cl::Buffer normals;  // valid when has_normals
    cl::Buffer uvs;      // valid when has_uvs
    int count = 0;
    bool has_normals = false, has_uvs = false;
};

class Tracer {
  public:
    explicit Tracer(ClContext& cl);

    void set_pixel_mapping(PixelMapping m) { mapping_ = m; }
    PixelMapping pixel_mapping() const { return mapping_; }

    // Renders with the counting variant of the trace program (-D REEL_COUNT_WORK): the same
    // image, bit for bit, plus TraceStats::node_visits and triangle_tests. Off by default:
    // the counters sit on traversal's critical path.
    void set_work_counting(bool on) { count_work_ = on; }

    // `triangles` holds scene.triangles on the device (the builder's input); `bvh` was built
    // over it. The scene's material ids, normals and UVs are uploaded as its features need
    // them. The camera is `camera` (already resolved by the caller).
    Image render(const FrameScene& scene, const cl::Buffer& triangles, const DeviceBvh& bvh,
                 const Camera& camera, const RenderSettings& settings, TraceStats* stats);

    // The same for geometry that already lives on the device (renderer/trace/device_rig.h): only
    // `shading`'s materials, textures and lights are read from the host (its geometry arrays
    // are ignored). Textures are uploaded only when the frame's texture set differs from the
    // last one uploaded (by pointer: frames share immutable textures, frame_scene.h).
    Image render(const FrameScene& shading, const DeviceGeometry& geometry, const DeviceBvh& bvh,
                 const Camera& camera, const RenderSettings& settings, TraceStats* stats);

    // The -D switches the last render() compiled the trace program with (the feature set of
    // that frame; see renderer/trace/scene_upload.h).
    const std::string& last_defines() const { return defines_; }
    const TraceAttributeBytes& attribute_bytes() const { return attribute_bytes_; }

  private:
    // GrowingBuffer::upload, counted in upload_bytes_.
    const cl::Buffer& upload(GrowingBuffer& b, const void* data, std::size_t bytes,
                             const char* what);

    ClContext& cl_;
    cl::Buffer placeholder_;  // bound to the arguments of attributes a frame does not have
    KernelVariants whitted_;
    cl::Kernel count_rays_;
    cl::Buffer totals_;  // REEL_COUNTER_COUNT 64-bit counts
    GrowingBuffer material_ids_, materials_, lights_, normals_, uvs_, texture_infos_, texels_;
    GrowingBuffer image_, counts_;
    std::vector<TexturePtr> uploaded_textures_;  // what texture_infos_ and texels_ hold
    std::size_t upload_bytes_ = 0;               // of the render() in progress

    WideLayout layout_;
    PixelMapping mapping_;
    std::string defines_;
    TraceAttributeBytes attribute_bytes_;
    bool count_work_ = false;
};

}  // namespace reel
