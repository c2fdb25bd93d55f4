#pragma once
// Each kind of builder served as the other (bvh/builder.h), so that every builder can be
// asked for a host tree or for a device tree. make_builder() and make_device_builder() use
// these; tests wrap a GpuBuilder of a chosen launch shape the same way.

#include <memory>
#include <vector>

#include "bvh/builder.h"
#include "kernels/host/growing_buffer.h"

namespace reel {

// A Builder over a DeviceBuilder: uploads the triangles, builds on the device, downloads the
// whole tree. The timings are the device build's (uploads and downloads are not in them).
class DownloadingBuilder : public Builder {
  public:
    DownloadingBuilder(ClContext& cl, std::unique_ptr<DeviceBuilder> device);

    const char* name() const override { return device_->name(); }
    Bvh build(std::span<const Triangle> triangles) override;
    std::span<const LevelCounters> last_levels() const override { return device_->last_levels(); }
    std::vector<int> last_level_nodes() override { return device_->last_level_nodes(); }

  private:
    ClContext& cl_;
    std::unique_ptr<DeviceBuilder> device_;
    GrowingBuffer triangles_;
};

// A DeviceBuilder over a host Builder: builds on the host (over the caller's host triangles,
// or over a read-back copy of the device ones when there are none) and uploads the tree into
// buffers it keeps for the next frame. The timings are the host build's. Host builders are
// references to compare against, so the read-back and upload are not counted.
class UploadingBuilder : public DeviceBuilder {
  public:
    UploadingBuilder(ClContext& cl, std::unique_ptr<Builder> host, const BuildSettings& settings);

    const char* name() const override { return host_->name(); }
    DeviceBvh build(const DeviceTriangles& triangles) override;
    TreeStats last_tree_stats() override;  // from the host tree it kept

  private:
    ClContext& cl_;
    std::unique_ptr<Builder> host_;
    BuildSettings settings_;  // the host builder's, for the SAH weights
    Bvh last_;
    std::vector<Triangle> read_back_;
    GrowingBuffer nodes_, indices_;
};

}  // namespace reel
