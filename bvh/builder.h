#pragma once
// The builder interfaces. Every builder takes the same BuildSettings and can be had either way:
//  - Builder: host triangles in, a host Bvh out (`reel bvh`, `reel bench scale`, the tests);
//  - DeviceBuilder: device triangles in, a DeviceBvh out (the frame loop, the tracer benches).
// The device builder ("gpu") is a DeviceBuilder by nature and the host builders are Builders;
// the factories wrap one kind as the other (bvh/builder_adapters.h), so callers never ask
// which builder they hold.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "bvh/bvh.h"
#include "bvh/device_bvh.h"
#include "bvh/tree_stats.h"
#include "kernels/shared/build_types.h"
#include "kernels/shared/primitive.h"

namespace reel {

class ClContext;

// The device builder of Sopin et al. (bvh/gpu_builder.h): what a job builds with unless its
// bvh.builder names a reference builder.
inline constexpr const char* kDeviceBuilder = "gpu";

// Per-build timings, all in milliseconds. Builds that run as kernels fill the stage fields
// from OpenCL profiling events; host builds fill only total_ms.
struct BuildTimings {
    double total_ms = 0;   // host wall time of build(), uploads and downloads excluded
    double device_ms = 0;  // sum of the build's kernel times (0 for host builders)
    double large_ms = 0, medium_ms = 0, small_ms = 0;   // per stage (bin+split+partition)
    double bin_ms = 0, split_ms = 0, partition_ms = 0;  // per kernel kind, all stages
    double other_ms = 0;     // bounds, planning, node emission, leaf output
    int launches = 0;        // kernel launches in the build
    int levels = 0;          // task-queue levels processed
    bool on_device = false;  // the build ran as kernels, so device_ms and the stages are set

    // A build's time as stats.csv and the EXR headers report it: the kernels' device time
    // where the build ran on the device (free of host overheads), else the host wall time.
    double reported_ms() const { return on_device ? device_ms : total_ms; }
};

class Builder {
  public:
    virtual ~Builder() = default;
    virtual const char* name() const = 0;
    // Builds over `triangles`; throws Error on non-finite input.
    virtual Bvh build(std::span<const Triangle> triangles) = 0;
    // Timings of the last build().
    const BuildTimings& last_timings() const { return timings_; }
    // The level counters of the last build, in level order, for builders that work level by
    // level on the device (what `reel bench` turns into bytes moved); empty otherwise.
    virtual std::span<const LevelCounters> last_levels() const { return {}; }
    // The hierarchy nodes of each level the last build queued, root level first, for builders
    // that build a binary hierarchy level by level on the device (lbvh: what reel bench's GPU
    // time model counts); empty otherwise. Read on demand, outside last_timings().
    virtual std::vector<int> last_level_nodes() { return {}; }

  protected:
    BuildTimings timings_;
};

// A frame's triangles as a DeviceBuilder receives them: on the device always, and on the
// host too where the caller has them (a host builder then reads those rather than the device
// copy; a rig posed on the device has none).
struct DeviceTriangles {
    cl::Buffer buffer;  // Triangle[count]
    int count = 0;
    std::span<const Triangle> host;  // the same triangles, or empty
};

class DeviceBuilder {
  public:
    virtual ~DeviceBuilder() = default;
    virtual const char* name() const = 0;
    // Builds over `triangles`. The returned buffers belong to the builder and are overwritten
    // by the next build(). Throws Error on non-finite input.
    virtual DeviceBvh build(const DeviceTriangles& triangles) = 0;
    const BuildTimings& last_timings() const { return timings_; }
    // As Builder::last_levels().
    virtual std::span<const LevelCounters> last_levels() const { return {}; }
    // As Builder::last_level_nodes().
    virtual std::vector<int> last_level_nodes() { return {}; }
    // tree_stats() of the last build's tree, without its nodes crossing to the host where the
    // builder can help it (the device builder reduces them on the device). Computed on
    // demand, outside last_timings().
    virtual TreeStats last_tree_stats() = 0;

  protected:
    BuildTimings timings_;
};

// "gpu" and "lbvh" (both need `cl`), "binned-cpu", "sweep", "embree", "embree-medium" and
// "embree-low" (when built with Embree). Both throw Error for an unknown name, listing the known
// ones.
std::unique_ptr<Builder> make_builder(const std::string& name, const BuildSettings& settings,
                                      ClContext* cl = nullptr);
std::unique_ptr<DeviceBuilder> make_device_builder(const std::string& name,
                                                   const BuildSettings& settings, ClContext& cl);
std::vector<std::string> builder_names();
// Whether make_builder(name) needs an OpenCL context (a caller that builds on the host only
// need not start one).
bool builder_needs_device(const std::string& name);

// Rejects NaN/Inf vertices before any build: Error naming the first bad triangle.
void require_finite(std::span<const Triangle> triangles);

}  // namespace reel
