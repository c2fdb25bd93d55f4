#include "kernels/host/device_choice.h"

#include <algorithm>
#include <cctype>

#include "kernels/host/error.h"

namespace reel {
namespace {

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::optional<std::size_t> first_of_type(const std::vector<DeviceDescription>& devices,
                                         DeviceType type) {
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if ((type == DeviceType::gpu && devices[i].is_gpu) ||
            (type == DeviceType::cpu && devices[i].is_cpu))
            return i;
    }
    return std::nullopt;
}

}  // namespace

DeviceType parse_device_type(const std::string& text) {
    if (text == "gpu") return DeviceType::gpu;
    if (text == "cpu") return DeviceType::cpu;
    if (text == "any") return DeviceType::any;
    throw Error("device type must be gpu, cpu or any, not '" + text + "'");
}

const char* to_string(DeviceType type) {
    switch (type) {
        case DeviceType::gpu:
            return "gpu";
        case DeviceType::cpu:
            return "cpu";
        case DeviceType::any:
            return "any";
    }
    return "?";
}

std::string describe_device_list(const std::vector<DeviceDescription>& devices) {
    std::string s;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if (i) s += "; ";
        s += "[" + std::to_string(i) + "] " + devices[i].platform + " / " + devices[i].name +
             (devices[i].is_gpu ? " (gpu)" : devices[i].is_cpu ? " (cpu)" : " (other)");
    }
    return s.empty() ? "none" : s;
}

DeviceChoice choose_device(const std::vector<DeviceDescription>& devices, DeviceType requested,
                           const std::optional<std::string>& override_substring) {
    if (devices.empty())
        throw Error(
            "no OpenCL device found (is an ICD such as pocl-opencl-icd installed? "
            "OCL_ICD_VENDORS may point elsewhere)");

    if (override_substring && !override_substring->empty()) {
        const std::string wanted = lowercase(*override_substring);
        for (std::size_t i = 0; i < devices.size(); ++i) {
            if (lowercase(devices[i].platform + " / " + devices[i].name).find(wanted) !=
                std::string::npos)
                return {i, ""};
        }
        throw Error("REEL_DEVICE='" + *override_substring +
                    "' matches no OpenCL platform or device; available: " +
                    describe_device_list(devices));
    }

    if (requested == DeviceType::any)
        return {first_of_type(devices, DeviceType::gpu).value_or(0), ""};
    if (auto i = first_of_type(devices, requested)) return {*i, ""};
    return {0, std::string("no OpenCL ") + to_string(requested) + " device; using " +
                   devices[0].platform + " / " + devices[0].name + " instead"};
}

}  // namespace reel
