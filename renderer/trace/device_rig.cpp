#include "renderer/trace/device_rig.h"

#include <string>

#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"

namespace reel {
namespace {

constexpr const char* kProgram = "rig/pose.cl";
constexpr std::size_t kLocalSize = 64;

static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "UVs upload as packed float2");

// A read-only device copy of `v` (at least one byte: OpenCL has no empty buffers).
template <typename T>
cl::Buffer upload_static(ClContext& cl, const std::vector<T>& v, const char* what,
                         std::size_t* total) {
    const std::size_t bytes = v.size() * sizeof(T);
    cl::Buffer b = cl.buffer(bytes, CL_MEM_READ_ONLY);
    if (bytes > 0)
        check_cl(cl.queue().enqueueWriteBuffer(b, CL_TRUE, 0, bytes, v.data()),
                 std::string("clEnqueueWriteBuffer(rig ") + what + ")");
    *total += bytes;
    return b;
}

}  // namespace

std::string rig_defines(bool normals, bool uvs) {
    std::string d;
    if (normals) d += "-D REEL_RIG_NORMALS";
    if (uvs) d += std::string(d.empty() ? "" : " ") + "-D REEL_RIG_UVS";
    return d;
}

DeviceRig::DeviceRig(ClContext& cl, const Rig& rig)
    : cl_(cl),
      matrix_count_(rig.matrix_count),
      weight_count_(rig.weight_count),
      pose_vertices_(
          cl.kernel(kProgram, "pose_vertices", rig_defines(rig.has_normals(), rig.has_uvs()))),
      assemble_triangles_(cl.kernel(kProgram, "assemble_triangles",
                                    rig_defines(rig.has_normals(), rig.has_uvs()))) {
    REEL_CHECK(rig.output_vertices() <= UINT32_MAX && rig.triangles.size() <= INT32_MAX);
    REEL_CHECK(rig.material_ids.size() == rig.triangles.size());
    params_.output_vertices = static_cast<u32>(rig.output_vertices());
    params_.triangles = static_cast<u32>(rig.triangles.size());
    params_.piece_count = static_cast<u32>(rig.pieces.size());
    params_.has_normals = rig.has_normals() ? 1u : 0u;
    params_.has_uvs = rig.has_uvs() ? 1u : 0u;

    std::size_t& bytes = static_bytes_;
    pieces_ = upload_static(cl, rig.pieces, "pieces", &bytes);
    output_piece_ = upload_static(cl, rig.output_piece, "output pieces", &bytes);
    positions_ = upload_static(cl, rig.positions, "positions", &bytes);
    normals_ = upload_static(cl, rig.normals, "normals", &bytes);
    position_deltas_ = upload_static(cl, rig.position_deltas, "position deltas", &bytes);
    normal_deltas_ = upload_static(cl, rig.normal_deltas, "normal deltas", &bytes);
    joints_ = upload_static(cl, rig.joints, "joints", &bytes);
    joint_weights_ = upload_static(cl, rig.weights, "joint weights", &bytes);
    rig_triangles_ = upload_static(cl, rig.triangles, "triangles", &bytes);
    uvs_ = upload_static(cl, rig.uvs, "uvs", &bytes);
    // The material ids never change with the pose: the tracer reads the static copy.
    geometry_.material_ids = upload_static(cl, rig.material_ids, "material ids", &bytes);

    const std::size_t vertices = rig.output_vertices(), triangles = rig.triangles.size();
    matrices_ = cl.buffer(matrix_count_ * sizeof(RigMatrix), CL_MEM_READ_ONLY);
    morph_weights_ = cl.buffer(weight_count_ * sizeof(float), CL_MEM_READ_ONLY);
    posed_positions_ = cl.buffer(vertices * sizeof(f32x4));
    posed_normals_ = cl.buffer(rig.has_normals() ? vertices * sizeof(f32x4) : 0);
    geometry_.count = static_cast<int>(triangles);
    geometry_.triangles = cl.buffer(triangles * sizeof(Triangle));
    geometry_.has_normals = rig.has_normals();
    geometry_.has_uvs = rig.has_uvs();
    geometry_.normals = cl.buffer(rig.has_normals() ? triangles * 9 * sizeof(float) : 0);
    geometry_.uvs = cl.buffer(rig.has_uvs() ? triangles * 6 * sizeof(float) : 0);
}

DeviceGeometry DeviceRig::pose(const RigPose& pose, RigStats* stats) {
    if (pose.matrices.size() != matrix_count_ || pose.weights.size() != weight_count_)
        throw Error("rig pose: " + std::to_string(pose.matrices.size()) + " matrices and " +
                    std::to_string(pose.weights.size()) + " morph weights for a rig of " +
                    std::to_string(matrix_count_) + " and " + std::to_string(weight_count_));
    if (params_.triangles == 0) return geometry_;  // nothing to pose (no launch of size 0)
    cl::CommandQueue& q = cl_.queue();
    // Non-blocking writes: the in-order queue runs the kernels after them, and the finish
    // below returns only when the device is done with the caller's pose (and the profiling
    // events are complete).
    if (!pose.matrices.empty())
        check_cl(
            q.enqueueWriteBuffer(matrices_, CL_FALSE, 0, pose.matrices.size() * sizeof(RigMatrix),
                                 pose.matrices.data()),
            "clEnqueueWriteBuffer(rig matrices)");
    if (!pose.weights.empty())
        check_cl(q.enqueueWriteBuffer(morph_weights_, CL_FALSE, 0,
                                      pose.weights.size() * sizeof(float), pose.weights.data()),
                 "clEnqueueWriteBuffer(rig morph weights)");
    bind_kernel_args(cl_, pose_vertices_, params_, global<const RigPiece>(pieces_),
                     global<const cl_uint>(output_piece_), global<const cl_float4>(positions_),
                     global<const cl_float4>(normals_), global<const cl_float4>(position_deltas_),
                     global<const cl_float4>(normal_deltas_), global<const cl_uint>(joints_),
                     global<const cl_float>(joint_weights_), global<const RigMatrix>(matrices_),
                     global<const cl_float>(morph_weights_), global<cl_float4>(posed_positions_),
                     global<cl_float4>(posed_normals_));
    const cl::Event posed = launch_kernel(q, pose_vertices_, params_.output_vertices, kLocalSize);
    bind_kernel_args(cl_, assemble_triangles_, params_, global<const RigTriangle>(rig_triangles_),
                     global<const cl_float4>(posed_positions_),
                     global<const cl_float4>(posed_normals_), global<const cl_float2>(uvs_),
                     global<Triangle>(geometry_.triangles), global<cl_float>(geometry_.normals),
                     global<cl_float>(geometry_.uvs));
    const cl::Event assembled =
        launch_kernel(q, assemble_triangles_, params_.triangles, kLocalSize);
    check_cl(q.finish(), "clFinish(rig pose)");
    if (stats) {
        stats->pose_ms = event_ms(posed) + event_ms(assembled);
        stats->upload_bytes = pose.bytes();
    }
    return geometry_;
}

}  // namespace reel
