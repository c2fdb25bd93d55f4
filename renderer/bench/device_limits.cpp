#include "renderer/bench/device_limits.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>

#include "kernels/host/context.h"
#include "kernels/host/kernel_args.h"

namespace reel {
namespace {

// Kept out of kernels/ on purpose: it measures the device, not reel. REEL_STRIDED picks the
// GPU's coalesced grid-stride loop; CPUs (PoCL) get a contiguous chunk per work-item, which
// is much faster there (kernels/NOTES.md).
constexpr const char* kSource = R"CL(
__kernel void copy_float4(__global const float4* src, __global float4* dst, const int n,
                          const int per) {
#ifdef REEL_STRIDED
    for (int i = (int)get_global_id(0); i < n; i += (int)get_global_size(0)) dst[i] = src[i];
#else
    const int lo = (int)get_global_id(0) * per, hi = min(n, lo + per);
    for (int i = lo; i < hi; ++i) dst[i] = src[i];
#endif
}
__kernel void empty(__global int* unused) {}
)CL";

constexpr int kCopyRepeats = 5;
constexpr int kLaunches = 500;

double wall_us(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

DeviceLimits measure_device_limits(ClContext& cl, std::size_t bytes) {
    const DeviceDescription& d = cl.device_description();
    if (d.max_alloc_bytes > 0) bytes = std::min<std::size_t>(bytes, d.max_alloc_bytes / 2);
    bytes = std::max<std::size_t>(bytes / 16, 1) * 16;
    const cl::Program& program =
        cl.program_from_source("device limits probe", kSource, d.is_gpu ? "-D REEL_STRIDED" : "");
    cl::Kernel copy(program, "copy_float4"), empty(program, "empty");
    cl::Buffer src = cl.buffer(bytes), dst = cl.buffer(bytes);
    auto& q = cl.queue();
    check_cl(q.enqueueFillBuffer(src, 1.0f, 0, bytes), "clEnqueueFillBuffer(bandwidth probe)");
    check_cl(q.enqueueFillBuffer(dst, 0.0f, 0, bytes), "clEnqueueFillBuffer(bandwidth probe)");

    const int n = static_cast<int>(bytes / 16);
    const std::size_t local = 64;
    // Enough work-items to fill the device: 8 groups per compute unit on a CPU, about one
    // item per 4 float4 on a GPU (capped, the loop strides over the rest).
    const std::size_t groups = d.is_gpu
                                   ? std::clamp<std::size_t>(n / (4 * local), 1, 65536)
                                   : std::max<std::size_t>(8 * std::max(1u, d.compute_units), 1);
    const std::size_t items = groups * local;
    const int per = static_cast<int>((n + items - 1) / items);
    bind_kernel_args(cl, copy, global<const cl_float4>(src), global<cl_float4>(dst), n, per);
    DeviceLimits limits;
    limits.copy_bytes = bytes;
    double best_ms = 0;
    for (int r = 0; r <= kCopyRepeats; ++r) {  // r = 0 is the warm-up (JIT, first touch)
        const cl::Event e = launch_kernel(q, copy, items, local);
        check_cl(q.finish(), "clFinish(bandwidth probe)");
        const double ms = event_ms(e);
        if (r > 0 && (best_ms == 0 || ms < best_ms)) best_ms = ms;
    }
    limits.copy_gb_per_s = best_ms > 0 ? 2.0 * bytes / (best_ms * 1e6) : 0;

    bind_kernel_args(cl, empty, global<int>(src));
    launch_kernel(q, empty, local, local);
    check_cl(q.finish(), "clFinish(launch probe)");
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kLaunches; ++i) launch_kernel(q, empty, local, local);
    check_cl(q.finish(), "clFinish(launch probe)");
    limits.launch_us = wall_us(start) / kLaunches;
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < kLaunches / 5; ++i) {
        launch_kernel(q, empty, local, local);
        check_cl(q.finish(), "clFinish(launch probe)");
    }
    limits.launch_sync_us = wall_us(start) / (kLaunches / 5);
    return limits;
}

MachineInfo machine_info(const ClContext* cl) {
    MachineInfo m;
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("processor", 0) == 0) ++m.cpu_threads;
        if (m.cpu_model.empty() && line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos) m.cpu_model = line.substr(colon + 2);
        }
    }
    if (m.cpu_model.empty()) m.cpu_model = "unknown";
    if (cl) {
        const DeviceDescription& d = cl->device_description();
        m.device = d.platform + " / " + d.name;
        m.device_type = d.is_gpu ? "gpu" : (d.is_cpu ? "cpu" : "other");
    }
    return m;
}

CsvTable machine_table(const MachineInfo& m, const DeviceLimits& l) {
    CsvTable t({"cpu_model", "cpu_threads", "device", "device_type", "copy_gb_per_s", "copy_bytes",
                "launch_us", "launch_sync_us"});
    t.add_row({m.cpu_model, csv_number(m.cpu_threads), m.device, m.device_type,
               csv_number(l.copy_gb_per_s), csv_number(static_cast<long long>(l.copy_bytes)),
               csv_number(l.launch_us), csv_number(l.launch_sync_us)});
    return t;
}

DeviceLimits write_machine_csv(ClContext& cl, const std::string& dir) {
    const DeviceLimits limits = measure_device_limits(cl);
    machine_table(machine_info(&cl), limits)
        .write((std::filesystem::path(dir) / "machine.csv").string());
    return limits;
}

void write_host_machine_csv(const std::string& dir) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    machine_table(machine_info(nullptr), DeviceLimits{nan, 0, nan, nan})
        .write((std::filesystem::path(dir) / "machine.csv").string());
}

}  // namespace reel
