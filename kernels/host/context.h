#pragma once
// The OpenCL context object: the chosen device, an in-order profiling queue for the work, a
// second queue for small reads that must not hold the work up, and the programs compiled for it
// (cached per source file and option string). It is the only piece of long-lived mutable state in
// reel; builders and the renderer borrow it.

#include <cstddef>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "kernels/host/check.h"
#include "kernels/host/device_choice.h"
#include "kernels/host/opencl.h"

namespace reel {

struct ClDeviceEntry {
    cl::Platform platform;
    cl::Device device;
    DeviceDescription description;
};

struct ClPlatformEntry {
    DeviceDescription platform;          // its platform fields only: name, vendor, ICD file
    std::vector<ClDeviceEntry> devices;  // empty for a platform with none (Clover, no GPU)
};

// Every platform the ICD loader offers, with its devices, in the loader's order. An ICD loader
// with no platforms gives an empty list, not an error.
std::vector<ClPlatformEntry> enumerate_cl_platforms();

// choose_device() over the devices of every platform, counted in platform order, with
// REEL_DEVICE from the environment and the platforms without devices named in its errors.
DeviceChoice choose_cl_device(const std::vector<ClPlatformEntry>& platforms,
                              const DeviceRequest& request);

// The device that choose_cl_device's index counts to.
const ClDeviceEntry& device_at(const std::vector<ClPlatformEntry>& platforms, std::size_t index);

// Whether every bind_kernel_args() (kernel_args.h) is checked against the kernel's declared
// arguments: on for the tests that check the bindings, since it builds every program with
// -cl-kernel-arg-info and queries each argument at every bind.
enum class KernelArgChecks { off, on };

class ClContext {
  public:
    // Picks the device by choose_device() with REEL_DEVICE from the environment.
    explicit ClContext(const DeviceRequest& requested = {},
                       KernelArgChecks checks = KernelArgChecks::off);

    ClContext(const ClContext&) = delete;
    ClContext& operator=(const ClContext&) = delete;

    const DeviceDescription& device_description() const { return entry_.description; }
    const std::string& warning() const { return warning_; }  // non-empty after a fallback

    const cl::Context& context() const { return context_; }
    const cl::Device& device() const { return entry_.device; }
    cl::CommandQueue& queue() { return queue_; }
    // In order too, and independent of queue(): a read queued here behind an event of queue()
    // does not delay the commands queued there after it. The device builder reads each
    // level's counts here while the next level runs.
    cl::CommandQueue& readback_queue() { return readback_queue_; }

    // kernels/<path> compiled with reel's fixed options (FP contraction off, correctly
    // rounded divide where the device has it) plus `defines`; cached per (path, defines).
    // Throws ClBuildError with the compiler's full log when the source does not compile.
    const cl::Program& program(const std::string& path, const std::string& defines = "");
    // A program of `source` that lives outside kernels/ (a probe of the device, not of reel),
    // built and cached the same way under `name`, so that its kernels' arguments are checked
    // like the others'.
    const cl::Program& program_from_source(const std::string& name, const std::string& source,
                                           const std::string& defines = "");
    cl::Kernel kernel(const std::string& path, const std::string& name,
                      const std::string& defines = "");

    // The option string a program is built with; part of the cache key.
    std::string build_options(const std::string& defines) const;

    bool checks_kernel_args() const { return check_kernel_args_; }
    // With checks on: the kernels whose arguments some bind_kernel_args() checked, by name.
    void note_kernel_args_checked(const cl::Kernel& kernel);
    const std::set<std::string>& kernels_with_checked_args() const { return checked_kernels_; }
    // Every kernel of every program this context has built, by name.
    std::set<std::string> kernels_of_built_programs() const;

    // A device buffer of `bytes` (at least 1, since OpenCL rejects empty buffers). On a CPU
    // device one of at least 2 MiB lives in host memory aligned to 2 MiB and marked for
    // transparent huge pages (madvise; CL_MEM_USE_HOST_PTR), unless REEL_HUGE_PAGES=0: the BVH,
    // its wide layout and the triangles are read at random by every ray: at 1M triangles about
    // 70 MB, some 18,000 pages of 4 KiB, far more than the TLB covers. Measured side by side
    // at 1M triangles: cast 1.03x, wide layout 1.10x. Embree gives its BVH memory the same hint.
    cl::Buffer buffer(std::size_t bytes, cl_mem_flags flags = CL_MEM_READ_WRITE);

  private:
    // The huge-page size of x86-64 Linux; see buffer().
    static constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
    cl::Buffer huge_page_buffer(std::size_t bytes, cl_mem_flags flags);
    // Builds `source` with `options` and caches it under `key`; `what` names it in errors.
    const cl::Program& build_program(const std::string& key, const std::string& what,
                                     const std::string& source, const std::string& options);

    ClDeviceEntry entry_;
    bool huge_pages_ = false;
    std::string warning_;
    cl::Context context_;
    cl::CommandQueue queue_, readback_queue_;
    std::map<std::string, cl::Program> programs_;
    bool check_kernel_args_ = false;
    std::set<std::string> checked_kernels_;
};

// Enqueues a 1-D launch of `global` work-items (rounded up to a multiple of `local`; the
// kernel guards its tail) with an explicit local size, since PoCL JIT-compiles once per
// distinct local size (POCL_NOTES.md). Returns the profiling event.
cl::Event launch_kernel(cl::CommandQueue& queue, const cl::Kernel& kernel, std::size_t global,
                        std::size_t local);

// Start-to-end device time of a completed, profiled command, in milliseconds.
double event_ms(const cl::Event& event);

}  // namespace reel
