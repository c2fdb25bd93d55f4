#pragma once
// A frame's device work as the frame loop (renderer/batch/frame_loop.h) drives it: upload the
// triangles (or pose the rig), build the BVH with the job's builder, trace. This header holds
// no OpenCL (the device objects live behind pointers), so that batch/ and the folders above it
// compile without it; only renderer/trace and renderer/bench see the OpenCL context.

#include <memory>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "bvh/tree_stats.h"
#include "kernels/host/device_choice.h"
#include "renderer/util/image.h"
#include "renderer/util/render_settings.h"
#include "sequences/frame_scene.h"
#include "sequences/rig.h"

namespace reel {

class ClContext;  // kernels/host/context.h

// The names bvh/builder.h's factory accepts (builder_names()) and its default, the device
// builder: what a job's bvh.builder may say, without bvh/builder.h's OpenCL.
std::vector<std::string> frame_builder_names();
const char* default_frame_builder();
// The builders that build on the device (builder_needs_device()), in builder_names()' order:
// what bvh.builder: auto chooses among (renderer/batch/builder_choice.h). The host reference
// builders are there for checking, not for speed.
std::vector<std::string> device_frame_builder_names();

// The OpenCL device a render runs on, opened as `request` asks (ClContext).
class RenderDevice {
  public:
    explicit RenderDevice(const DeviceRequest& request);
    ~RenderDevice();
    RenderDevice(const RenderDevice&) = delete;
    RenderDevice& operator=(const RenderDevice&) = delete;

    // Non-empty after a fallback to another device than the one asked for.
    const std::string& warning() const;
    // The device's name, as stats.csv and the summary give it.
    const std::string& name() const;

    ClContext& context() { return *cl_; }

  private:
    std::unique_ptr<ClContext> cl_;
};

// What one frame's device work made and measured; the frame loop copies the numbers into the
// frame's stats.csv row (renderer/batch/stats_csv.h names each column).
struct FrameWork {
    Image image;
    std::string builder;  // the name of the builder that built the frame's BVH
    TreeStats tree;       // of the frame's BVH: the builder's last_tree_stats()
    int triangles = 0;
    long long upload_bytes = 0;  // host->device, the rig's static arrays included in frame 1
    double pose_ms = 0;          // posing the rig on the device; 0 for host geometry
    // The build (BuildTimings::reported_ms() and its stages and kernel kinds).
    double build_ms = 0;
    double build_large_ms = 0, build_medium_ms = 0, build_small_ms = 0;
    double build_bin_ms = 0, build_split_ms = 0, build_partition_ms = 0;
    double trace_ms = 0;   // TraceStats::trace_ms
    double layout_ms = 0;  // the part of trace_ms spent on the 8-wide layout (TraceStats)
    long long primary_rays = 0, shadow_rays = 0, secondary_rays = 0;
    long long rays() const { return primary_rays + shadow_rays + secondary_rays; }
};

// The per-frame device work: upload (or pose), build, trace.
class FrameRenderer {
  public:
    // `builder` is one of frame_builder_names(), built with `bvh`. With a rig
    // (Sequence::rig()), frames are posed on the device and render() takes the pose; the
    // rig's static arrays are uploaded here, once.
    FrameRenderer(RenderDevice& device, const std::string& builder, const BuildSettings& bvh,
                  const Rig* rig);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    // `pose` is the frame's rig pose when there is a rig; `scene` then has no geometry arrays
    // (Sequence::evaluate_posed). `camera` is already resolved by the caller.
    FrameWork render(const FrameScene& scene, const RigPose* pose, const Camera& camera,
                     const RenderSettings& settings);

    // Builds the frames rendered from now on with `builder` (one of frame_builder_names()),
    // made with the same settings on first use and kept, so that switching back and forth
    // (bvh.builder: auto) reuses each builder's buffers.
    void use_builder(const std::string& builder);

  private:
    struct Devices;
    std::unique_ptr<Devices> devices_;
};

}  // namespace reel
