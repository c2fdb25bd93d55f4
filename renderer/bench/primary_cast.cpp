#include "renderer/bench/primary_cast.h"

#include <cstring>

#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"
#include "kernels/shared/trace_types.h"
#include "renderer/trace/scene_upload.h"

namespace reel {
namespace {

constexpr const char* kProgram = "bench/cast.cl";

}  // namespace

PrimaryCaster::PrimaryCaster(ClContext& cl)
    : cl_(cl),
      mapping_(pixel_mapping_from_environment(cl.device_description())),
      cast_(cl, kProgram, "cast_primary"),
      placeholder_(cl.buffer(16, CL_MEM_READ_ONLY)),
      overflow_(cl.buffer(sizeof(cl_int))),
      layout_(cl) {}

PrimaryHits PrimaryCaster::cast(const cl::Buffer& triangles, const DeviceBvh& bvh,
                                const Camera& camera, const RenderSettings& settings) {
    validate_render_settings(settings);
    const int n = bvh.triangles;
    const TraceParams params = to_trace_params(camera, settings, 0, n);
    const int spp = params.samples_x * params.samples_y;
    const std::size_t rays = static_cast<std::size_t>(settings.width) * settings.height * spp;
    if (rays * sizeof(cl_int2) > hits_capacity_) {
        hits_ = cl_.buffer(rays * sizeof(cl_int2));
        hits_capacity_ = rays * sizeof(cl_int2);
    }
    auto& q = cl_.queue();
    const cl_int zero = 0;
    check_cl(q.enqueueFillBuffer(overflow_, zero, 0, sizeof zero), "clEnqueueFillBuffer(overflow)");

    PrimaryHits out;
    const bool empty = n == 0;
    const cl::Buffer* nodes = &placeholder_;
    if (!empty) {
        nodes = &layout_.convert(bvh).nodes;
        out.layout_ms = layout_.last_ms();
    }
    cl::Kernel& kernel = cast_.get(pixel_mapping_defines(mapping_));
    bind_kernel_args(cl_, kernel, global<const Triangle>(empty ? placeholder_ : triangles),
                     global<const WideNode>(*nodes),
                     global<const BvhNode>(empty ? placeholder_ : bvh.nodes),
                     global<const cl_int>(empty ? placeholder_ : bvh.tri_indices), params,
                     global<cl_int2>(hits_), global<cl_int>(overflow_));
    const cl::Event event =
        launch_kernel(q, kernel, trace_work_items(params, mapping_), REEL_TRACE_WG);

    std::vector<cl_int2> hits(rays);
    check_cl(q.enqueueReadBuffer(hits_, CL_TRUE, 0, rays * sizeof(cl_int2), hits.data()),
             "clEnqueueReadBuffer(primary hits)");
    cl_int overflow = 0;
    check_cl(q.enqueueReadBuffer(overflow_, CL_TRUE, 0, sizeof overflow, &overflow),
             "clEnqueueReadBuffer(overflow)");
    if (overflow != 0)
        throw InternalError("primary cast: traversal stack overflow (BVH deeper than the cap?)");
    out.cast_ms = out.layout_ms + event_ms(event);
    out.prims.resize(rays);
    out.t.resize(rays);
    for (std::size_t r = 0; r < rays; ++r) {
        out.prims[r] = hits[r].s[0];
        std::memcpy(&out.t[r], &hits[r].s[1], sizeof(float));
    }
    return out;
}

}  // namespace reel
