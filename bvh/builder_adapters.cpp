#include "bvh/builder_adapters.h"

#include <utility>

namespace reel {

DownloadingBuilder::DownloadingBuilder(ClContext& cl, std::unique_ptr<DeviceBuilder> device)
    : cl_(cl), device_(std::move(device)) {}

Bvh DownloadingBuilder::build(std::span<const Triangle> triangles) {
    DeviceTriangles input;
    input.buffer = triangles_.upload(cl_, triangles.data(), triangles.size_bytes(), "triangles");
    input.count = static_cast<int>(triangles.size());
    input.host = triangles;
    const DeviceBvh bvh = device_->build(input);
    timings_ = device_->last_timings();
    return download(cl_, bvh);
}

UploadingBuilder::UploadingBuilder(ClContext& cl, std::unique_ptr<Builder> host,
                                   const BuildSettings& settings)
    : cl_(cl), host_(std::move(host)), settings_(settings) {}

DeviceBvh UploadingBuilder::build(const DeviceTriangles& triangles) {
    std::span<const Triangle> host = triangles.host;
    if (host.empty() && triangles.count > 0) {
        read_back_.resize(static_cast<std::size_t>(triangles.count));
        check_cl(
            cl_.queue().enqueueReadBuffer(triangles.buffer, CL_TRUE, 0,
                                          read_back_.size() * sizeof(Triangle), read_back_.data()),
            "clEnqueueReadBuffer(triangles)");
        host = read_back_;
    }
    last_ = host_->build(host);
    timings_ = host_->last_timings();
    return upload(cl_, last_, nodes_, indices_);
}

TreeStats UploadingBuilder::last_tree_stats() { return tree_stats(last_, settings_); }

}  // namespace reel
