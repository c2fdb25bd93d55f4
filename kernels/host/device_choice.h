#pragma once
// Which OpenCL device reel runs on: `device.type` from the job (gpu | cpu | any) and the
// REEL_DEVICE environment override (a case-insensitive substring of platform or device
// name). Pure functions over a device list, so the policy is testable without hardware.

#include <optional>
#include <string>
#include <vector>

namespace reel {

enum class DeviceType { gpu, cpu, any };

DeviceType parse_device_type(const std::string& text);  // throws Error on anything else
const char* to_string(DeviceType type);

struct DeviceDescription {
    std::string platform;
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

struct DeviceChoice {
    std::size_t index = 0;  // into the device list
    std::string warning;    // non-empty when the request could not be met exactly
};

// The rule: REEL_DEVICE (when set and non-empty) picks the first device whose
// "platform / name" contains it, or fails listing what exists. Otherwise `gpu` and `cpu`
// pick the first device of that type and fall back to any device with a warning; `any`
// prefers a GPU. Throws Error when there is no device at all.
DeviceChoice choose_device(const std::vector<DeviceDescription>& devices, DeviceType requested,
                           const std::optional<std::string>& override_substring);

std::string describe_device_list(const std::vector<DeviceDescription>& devices);

}  // namespace reel
