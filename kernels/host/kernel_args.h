#pragma once
// Binding a kernel's arguments with the types the kernel declares, checkably. Each argument
// is a value (its C++ type names the OpenCL C one) or global<T>(buffer), a `__global T*`
// (`__global const T*` for global<const T>). bind_kernel_args() sets them in order; when the
// ClContext checks kernel arguments (tests: KernelArgChecks::on, which compiles every program
// with -cl-kernel-arg-info), it also compares each one with what the compiled kernel declares
// (type name, address space, a pointee's const) and throws InternalError on a mismatch, so a
// kernel and the host code that binds it cannot drift apart unnoticed.

#include <string>
#include <type_traits>
#include <vector>

#include "kernels/host/context.h"
#include "kernels/shared/bin.h"
#include "kernels/shared/build_params.h"
#include "kernels/shared/build_types.h"
#include "kernels/shared/bvh_node.h"
#include "kernels/shared/primitive.h"
#include "kernels/shared/rig_types.h"
#include "kernels/shared/trace_types.h"
#include "kernels/shared/wide_node.h"

namespace reel {

// The OpenCL C name of a type the host passes or points at.
template <typename T>
inline constexpr const char* kClTypeName = nullptr;
template <>
inline constexpr const char* kClTypeName<cl_int> = "int";
template <>
inline constexpr const char* kClTypeName<cl_float> = "float";
template <>
inline constexpr const char* kClTypeName<cl_double> = "double";
template <>
inline constexpr const char* kClTypeName<cl_uint> = "uint";
template <>
inline constexpr const char* kClTypeName<cl_ulong> = "ulong";
template <>
inline constexpr const char* kClTypeName<cl_int2> = "int2";
template <>
inline constexpr const char* kClTypeName<cl_int4> = "int4";
template <>
inline constexpr const char* kClTypeName<cl_int8> = "int8";
template <>
inline constexpr const char* kClTypeName<cl_uint8> = "uint8";
template <>
inline constexpr const char* kClTypeName<cl_float2> = "float2";
template <>
inline constexpr const char* kClTypeName<cl_float4> = "float4";
template <>
inline constexpr const char* kClTypeName<cl_uchar4> = "uchar4";
template <>
inline constexpr const char* kClTypeName<Aabb> = "Aabb";
template <>
inline constexpr const char* kClTypeName<Bin> = "Bin";
template <>
inline constexpr const char* kClTypeName<Bounds6> = "Bounds6";
template <>
inline constexpr const char* kClTypeName<BuildParams> = "BuildParams";
template <>
inline constexpr const char* kClTypeName<BuildTask> = "BuildTask";
template <>
inline constexpr const char* kClTypeName<BuildTotals> = "BuildTotals";
template <>
inline constexpr const char* kClTypeName<BvhNode> = "BvhNode";
template <>
inline constexpr const char* kClTypeName<ChildCentroids> = "ChildCentroids";
template <>
inline constexpr const char* kClTypeName<EmitCounts> = "EmitCounts";
template <>
inline constexpr const char* kClTypeName<GroupMap> = "GroupMap";
template <>
inline constexpr const char* kClTypeName<IdRange> = "IdRange";
template <>
inline constexpr const char* kClTypeName<LevelCounters> = "LevelCounters";
template <>
inline constexpr const char* kClTypeName<PlanCounts> = "PlanCounts";
template <>
inline constexpr const char* kClTypeName<RigMatrix> = "RigMatrix";
template <>
inline constexpr const char* kClTypeName<RigParams> = "RigParams";
template <>
inline constexpr const char* kClTypeName<RigPiece> = "RigPiece";
template <>
inline constexpr const char* kClTypeName<RigTriangle> = "RigTriangle";
template <>
inline constexpr const char* kClTypeName<SplitDecision> = "SplitDecision";
template <>
inline constexpr const char* kClTypeName<StageTask> = "StageTask";
template <>
inline constexpr const char* kClTypeName<SubtreeRecord> = "SubtreeRecord";
template <>
inline constexpr const char* kClTypeName<TextureInfo> = "TextureInfo";
template <>
inline constexpr const char* kClTypeName<TraceLight> = "TraceLight";
template <>
inline constexpr const char* kClTypeName<TraceMaterial> = "TraceMaterial";
template <>
inline constexpr const char* kClTypeName<TraceParams> = "TraceParams";
template <>
inline constexpr const char* kClTypeName<Triangle> = "Triangle";
template <>
inline constexpr const char* kClTypeName<WideNode> = "WideNode";

// A buffer bound as `__global T*`.
template <typename T>
struct GlobalArg {
    const cl::Buffer& buffer;
};

template <typename T>
GlobalArg<T> global(const cl::Buffer& buffer) {
    static_assert(kClTypeName<std::remove_const_t<T>> != nullptr, "no OpenCL C name for T");
    return {buffer};
}

// What one argument must be declared as.
struct KernelArgSpec {
    std::string type_name;  // as clGetKernelArgInfo spells it: "int", "BvhNode*"
    cl_kernel_arg_address_qualifier address = CL_KERNEL_ARG_ADDRESS_PRIVATE;
    bool pointee_const = false;
};

template <typename T>
KernelArgSpec kernel_arg_spec(const GlobalArg<T>&) {
    return {std::string(kClTypeName<std::remove_const_t<T>>) + "*", CL_KERNEL_ARG_ADDRESS_GLOBAL,
            std::is_const_v<T>};
}

template <typename T>
KernelArgSpec kernel_arg_spec(const T&) {
    static_assert(kClTypeName<T> != nullptr, "no OpenCL C name for this argument's type");
    return {kClTypeName<T>, CL_KERNEL_ARG_ADDRESS_PRIVATE, false};
}

template <typename T>
cl_int set_kernel_arg(cl::Kernel& kernel, cl_uint index, const GlobalArg<T>& arg) {
    return kernel.setArg(index, arg.buffer);
}

template <typename T>
cl_int set_kernel_arg(cl::Kernel& kernel, cl_uint index, const T& value) {
    return kernel.setArg(index, value);
}

// Compares `specs` with the compiled kernel's argument info (and their count); throws
// InternalError naming the kernel and argument that differ.
void check_kernel_args(const cl::Kernel& kernel, const std::vector<KernelArgSpec>& specs);

// Sets every argument of `kernel` in order, naming the kernel and argument on failure, and
// checks them when `cl` checks kernel arguments.
template <typename... Args>
void bind_kernel_args(ClContext& cl, cl::Kernel& kernel, const Args&... args) {
    cl_uint index = 0;
    auto set_one = [&](const auto& arg) {
        const cl_int status = set_kernel_arg(kernel, index, arg);
        if (status != CL_SUCCESS)
            check_cl(status, "clSetKernelArg(" + kernel.getInfo<CL_KERNEL_FUNCTION_NAME>() +
                                 ", arg " + std::to_string(index) + ")");
        ++index;
    };
    (set_one(args), ...);
    if (cl.checks_kernel_args()) {
        check_kernel_args(kernel, {kernel_arg_spec(args)...});
        cl.note_kernel_args_checked(kernel);
    }
}

}  // namespace reel
