#include "renderer/trace/frame_renderer.h"

#include <map>

#include "bvh/builder.h"
#include "kernels/host/context.h"
#include "kernels/host/error.h"
#include "kernels/host/growing_buffer.h"
#include "renderer/trace/device_rig.h"
#include "renderer/trace/tracer.h"

namespace reel {

std::vector<std::string> frame_builder_names() { return builder_names(); }

const char* default_frame_builder() { return kDeviceBuilder; }

std::vector<std::string> device_frame_builder_names() {
    std::vector<std::string> names;
    for (const std::string& n : builder_names())
        if (builder_needs_device(n)) names.push_back(n);
    return names;
}

RenderDevice::RenderDevice(const DeviceRequest& request)
    : cl_(std::make_unique<ClContext>(request)) {}

RenderDevice::~RenderDevice() = default;

const std::string& RenderDevice::warning() const { return cl_->warning(); }

const std::string& RenderDevice::name() const { return cl_->device_description().name; }

// The device objects a FrameRenderer holds.
struct FrameRenderer::Devices {
    Devices(ClContext& cl, const std::string& builder_name, const BuildSettings& bvh)
        : cl(cl), tracer(cl), settings(bvh) {
        use(builder_name);
    }

    void use(const std::string& name) {
        std::unique_ptr<DeviceBuilder>& b = builders[name];
        if (!b) b = make_device_builder(name, settings, cl);
        builder = b.get();
    }

    // Any builder, device or host (bvh/builder.h): a host builder reads the scene's triangles,
    // or a posed rig's read back from the device.
    DeviceBvh build(const FrameScene& scene, const DeviceGeometry& geometry, FrameWork& out) {
        const int n = geometry.count;
        if (n == 0) return DeviceBvh{};  // the tracer binds placeholders for an empty scene
        DeviceTriangles input;
        input.buffer = geometry.triangles;
        input.count = n;
        if (!rig) input.host = scene.triangles;
        const DeviceBvh bvh = builder->build(input);
        const BuildTimings& t = builder->last_timings();
        out.builder = builder->name();
        out.build_ms = t.reported_ms();
        out.build_large_ms = t.large_ms;
        out.build_medium_ms = t.medium_ms;
        out.build_small_ms = t.small_ms;
        out.build_bin_ms = t.bin_ms;
        out.build_split_ms = t.split_ms;
        out.build_partition_ms = t.partition_ms;
        // The CSV's tree columns: reduced over the nodes on the device for the device
        // builder (a few numbers cross instead of node_count x 32 bytes), from the host tree
        // for a host builder.
        out.tree = builder->last_tree_stats();
        return bvh;
    }

    ClContext& cl;
    Tracer tracer;
    BuildSettings settings;
    std::map<std::string, std::unique_ptr<DeviceBuilder>> builders;  // by name, made on use
    DeviceBuilder* builder = nullptr;                                // the one in use
    std::unique_ptr<DeviceRig> rig;
    std::size_t pending_upload_bytes = 0;  // the rig's static arrays, counted in frame 1
    GrowingBuffer triangles;               // the frame's triangles, unless a rig poses them
};

FrameRenderer::FrameRenderer(RenderDevice& device, const std::string& builder,
                             const BuildSettings& bvh, const Rig* rig)
    : devices_(std::make_unique<Devices>(device.context(), builder, bvh)) {
    if (rig) {
        devices_->rig = std::make_unique<DeviceRig>(device.context(), *rig);
        devices_->pending_upload_bytes = devices_->rig->static_bytes();
    }
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::use_builder(const std::string& builder) { devices_->use(builder); }

FrameWork FrameRenderer::render(const FrameScene& scene, const RigPose* pose, const Camera& camera,
                                const RenderSettings& settings) {
    Devices& d = *devices_;
    REEL_CHECK((d.rig != nullptr) == (pose != nullptr));
    FrameWork out;
    long long upload_bytes = static_cast<long long>(d.pending_upload_bytes);
    d.pending_upload_bytes = 0;
    DeviceGeometry geometry;
    if (d.rig) {
        RigStats rs;
        geometry = d.rig->pose(*pose, &rs);
        out.pose_ms = rs.pose_ms;
        upload_bytes += static_cast<long long>(rs.upload_bytes);
    } else {
        const std::size_t bytes = scene.triangles.size() * sizeof(Triangle);
        geometry.triangles = d.triangles.upload(d.cl, scene.triangles.data(), bytes, "triangles");
        geometry.count = static_cast<int>(scene.triangles.size());
        upload_bytes += static_cast<long long>(bytes);
    }
    out.triangles = geometry.count;
    const DeviceBvh bvh = d.build(scene, geometry, out);
    TraceStats ts;
    out.image = d.rig ? d.tracer.render(scene, geometry, bvh, camera, settings, &ts)
                      : d.tracer.render(scene, geometry.triangles, bvh, camera, settings, &ts);
    out.upload_bytes = upload_bytes + static_cast<long long>(ts.upload_bytes);
    out.trace_ms = ts.trace_ms;
    out.layout_ms = ts.layout_ms;
    out.primary_rays = ts.primary_rays;
    out.shadow_rays = ts.shadow_rays;
    out.secondary_rays = ts.secondary_rays;
    return out;
}

}  // namespace reel
