#pragma once
// A rig (sequences/rig.h) living on the device: its static arrays are uploaded once, and each
// frame pose() uploads only the pose (node and joint matrices, morph weights) and runs
// kernels/rig/pose.cl, which writes the frame's triangle soup straight into the buffer the BVH
// builder reads, plus the vertex normals and UVs the tracer reads.

#include <cstddef>
#include <string>

#include "kernels/host/context.h"
#include "renderer/trace/tracer.h"
#include "sequences/rig.h"

namespace reel {

struct RigStats {
    double pose_ms = 0;            // device time of the posing kernels, from profiling events
    std::size_t upload_bytes = 0;  // host->device bytes of the pose
};

// The -D switches of kernels/rig/pose.cl for a rig with (or without) normals and UVs.
std::string rig_defines(bool normals, bool uvs);

class DeviceRig {
  public:
    // Uploads `rig` (which must outlive nothing: the device keeps its own copy).
    DeviceRig(ClContext& cl, const Rig& rig);

    // Poses the rig: the returned geometry's buffers belong to this object and are
    // overwritten by the next pose(). Throws Error when the pose does not fit the rig.
    DeviceGeometry pose(const RigPose& pose, RigStats* stats = nullptr);

    std::size_t static_bytes() const { return static_bytes_; }

  private:
    ClContext& cl_;
    RigParams params_{};
    std::size_t matrix_count_ = 0, weight_count_ = 0, static_bytes_ = 0;
    cl::Kernel pose_vertices_, assemble_triangles_;
    // Static, uploaded once.
    cl::Buffer pieces_, output_piece_, positions_, normals_, position_deltas_, normal_deltas_;
    cl::Buffer joints_, joint_weights_, rig_triangles_, uvs_;
    // Per frame: the pose in, the posed vertices and the soup out.
    cl::Buffer matrices_, morph_weights_, posed_positions_, posed_normals_;
    DeviceGeometry geometry_;
};

}  // namespace reel
