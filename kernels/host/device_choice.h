#pragma once
// Which OpenCL device reel runs on, among every platform the ICD loader offers (PoCL, Mesa's
// rusticl and Clover, a GPU vendor's driver, Oclgrind): `device.type` (gpu | cpu | any) and
// `device.platform` from the job or the command line, and the REEL_DEVICE environment
// override. Pure functions over a device list, so the policy is testable without hardware.

#include <optional>
#include <string>
#include <vector>

namespace reel {

enum class DeviceType { gpu, cpu, any };

DeviceType parse_device_type(const std::string& text);  // throws Error on anything else
const char* to_string(DeviceType type);

// What the job asks for. An empty platform means reel's default order (choose_device).
struct DeviceRequest {
    DeviceType type = DeviceType::any;
    // Matched case-insensitively as a substring of the platform's name, vendor or ICD file
    // name, so `pocl`, `rusticl`, `clover` and `oclgrind` each name one implementation.
    std::string platform;

    DeviceRequest() = default;
    DeviceRequest(DeviceType t, std::string p = {}) : type(t), platform(std::move(p)) {}
};

struct DeviceDescription {
    std::string platform;
    std::string vendor;    // CL_PLATFORM_VENDOR
    std::string icd_file;  // e.g. "pocl.icd"; empty when the loader's file is not known
    std::string name;
    bool is_gpu = false;
    bool is_cpu = false;
    unsigned compute_units = 0;
    unsigned long long global_mem_bytes = 0;
    unsigned long long local_mem_bytes = 0;
    unsigned long long max_alloc_bytes = 0;
    std::size_t max_work_group_size = 0;
    std::string version;           // CL_DEVICE_VERSION
    std::string opencl_c_version;  // CL_DEVICE_OPENCL_C_VERSION
    std::string driver_version;
    bool correctly_rounded_divide_sqrt = false;
    bool fp64 = false;  // cl_khr_fp64: double in kernels (the device-side tree statistics)
};

// The implementation behind a platform, for the default order and for the few options that
// depend on the compiler (ClContext::build_options).
enum class ClImplementation { pocl, rusticl, oclgrind, other };
ClImplementation implementation_of(const DeviceDescription& device);

// Why a device cannot run reel's kernels (they are OpenCL C 1.2), or empty when it can.
std::string unusable_reason(const DeviceDescription& device);

struct DeviceChoice {
    std::size_t index = 0;  // into the device list
    std::string reason;     // why this one, for `reel devices`
    std::string warning;    // non-empty when the request could not be met exactly
};

// The rule. REEL_DEVICE (when set and non-empty) picks the first device, in the order below,
// whose "platform / name" contains it. Otherwise the candidates are the usable devices of
// the platforms that request.platform matches (every platform when it is empty; an unknown
// name is an error listing the platforms), of request.type when there are any (else the
// first of any type, with a warning), taken in this order:
//   1. a GPU that is not also a CPU;  2. PoCL;  3. rusticl;  4. anything else;
// ties by platform name, then by device index. Oclgrind reports itself as every type at
// once and simulates each work-item, so it is a candidate only when named, or when it is
// the only platform there is (under the `oclgrind` wrapper). A device that cannot build
// reel's kernels (unusable_reason) is never chosen. Throws Error when nothing fits, naming the
// `idle_platforms` (platforms that offer no device, described by their platform fields) where
// the request matches one or nothing was found.
DeviceChoice choose_device(const std::vector<DeviceDescription>& devices,
                           const DeviceRequest& request,
                           const std::optional<std::string>& override_substring,
                           const std::vector<DeviceDescription>& idle_platforms = {});

std::string describe_device_list(const std::vector<DeviceDescription>& devices);

}  // namespace reel
