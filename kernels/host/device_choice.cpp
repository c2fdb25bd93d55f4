#include "kernels/host/device_choice.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <numeric>

#include "kernels/host/error.h"

namespace reel {
namespace {

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool contains(const std::string& haystack, const std::string& lowercase_needle) {
    return lowercase(haystack).find(lowercase_needle) != std::string::npos;
}

// The default order's rank (choose_device): lower comes first.
int preference_rank(const DeviceDescription& d) {
    if (d.is_gpu && !d.is_cpu) return 0;
    switch (implementation_of(d)) {
        case ClImplementation::pocl:
            return 1;
        case ClImplementation::rusticl:
            return 2;
        default:
            return 3;
    }
}

// Device indices in the default order: rank, then platform name, then the device's index,
// which follows the list's order within a platform.
std::vector<std::size_t> in_preference_order(const std::vector<DeviceDescription>& devices) {
    std::vector<std::size_t> order(devices.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const int ra = preference_rank(devices[a]), rb = preference_rank(devices[b]);
        if (ra != rb) return ra < rb;
        return devices[a].platform < devices[b].platform;
    });
    return order;
}

bool matches_platform(const DeviceDescription& d, const std::string& lowercase_wanted) {
    return contains(d.platform, lowercase_wanted) || contains(d.vendor, lowercase_wanted) ||
           contains(d.icd_file, lowercase_wanted);
}

std::string platform_list(const std::vector<DeviceDescription>& devices) {
    std::vector<std::string> names;
    for (const DeviceDescription& d : devices) {
        std::string n = d.platform;
        if (!d.icd_file.empty()) n += " (" + d.icd_file + ")";
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    }
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// "rusticl (rusticl.icd, no device; ...)": a platform without devices, and what would give it one.
std::string idle_platform_text(const DeviceDescription& p) {
    std::string s = p.platform + " (" + (p.icd_file.empty() ? "" : p.icd_file + ", ") + "no device";
    if (implementation_of(p) == ClImplementation::rusticl)
        s += "; RUSTICL_ENABLE=swrast enables its CPU device";
    return s + ")";
}

std::string why_first(const DeviceDescription& d) {
    if (preference_rank(d) == 0) return "the first GPU that is not also a CPU";
    if (implementation_of(d) == ClImplementation::pocl) return "no GPU; PoCL comes next";
    if (implementation_of(d) == ClImplementation::rusticl)
        return "no GPU or PoCL; rusticl comes next";
    return "no GPU, PoCL or rusticl";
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

ClImplementation implementation_of(const DeviceDescription& d) {
    const std::string platform = lowercase(d.platform);
    if (platform == "portable computing language" || contains(d.vendor, "pocl"))
        return ClImplementation::pocl;
    if (platform == "rusticl") return ClImplementation::rusticl;
    if (platform == "oclgrind") return ClImplementation::oclgrind;
    return ClImplementation::other;
}

std::string unusable_reason(const DeviceDescription& d) {
    int major = 0, minor = 0;
    if (std::sscanf(d.opencl_c_version.c_str(), "OpenCL C %d.%d", &major, &minor) == 2 &&
        major * 10 + minor < 12)
        return "offers " + d.opencl_c_version + "; reel's kernels need OpenCL C 1.2";
    return "";
}

std::string describe_device_list(const std::vector<DeviceDescription>& devices) {
    std::string s;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if (i) s += "; ";
        s += "[" + std::to_string(i) + "] " + devices[i].platform + " / " + devices[i].name +
             (devices[i].is_gpu && devices[i].is_cpu ? " (gpu+cpu)"
              : devices[i].is_gpu                    ? " (gpu)"
              : devices[i].is_cpu                    ? " (cpu)"
                                                     : " (other)");
    }
    return s.empty() ? "none" : s;
}

DeviceChoice choose_device(const std::vector<DeviceDescription>& devices,
                           const DeviceRequest& request,
                           const std::optional<std::string>& override_substring,
                           const std::vector<DeviceDescription>& idle_platforms) {
    const std::string wanted = lowercase(request.platform);
    for (const DeviceDescription& p : idle_platforms)
        if (!request.platform.empty() && matches_platform(p, wanted) &&
            std::none_of(devices.begin(), devices.end(),
                         [&](const DeviceDescription& d) { return matches_platform(d, wanted); }))
            throw Error("device.platform '" + request.platform + "' names a platform without " +
                        "devices: " + idle_platform_text(p));
    if (devices.empty()) {
        std::string idle;
        for (const DeviceDescription& p : idle_platforms)
            idle += (idle.empty() ? "" : "; ") + idle_platform_text(p);
        throw Error(
            "no OpenCL device found (is an ICD such as pocl-opencl-icd installed? "
            "OCL_ICD_VENDORS may point elsewhere)" +
            (idle.empty() ? std::string() : "; platforms without devices: " + idle));
    }
    const std::vector<std::size_t> order = in_preference_order(devices);

    if (override_substring && !override_substring->empty()) {
        const std::string wanted = lowercase(*override_substring);
        for (std::size_t i : order)
            if (contains(devices[i].platform + " / " + devices[i].name, wanted))
                return {i, "REEL_DEVICE='" + *override_substring + "'", ""};
        throw Error(
            "REEL_DEVICE='" + *override_substring +
            "' matches no OpenCL platform or device; available: " + describe_device_list(devices));
    }

    const bool named = !request.platform.empty();
    const bool only_oclgrind =
        std::all_of(devices.begin(), devices.end(), [](const DeviceDescription& d) {
            return implementation_of(d) == ClImplementation::oclgrind;
        });
    std::vector<std::size_t> candidates;
    std::string refused;  // why the named platform's devices are not candidates
    for (std::size_t i : order) {
        const DeviceDescription& d = devices[i];
        if (named && !matches_platform(d, wanted)) continue;
        if (const std::string why = unusable_reason(d); !why.empty()) {
            refused = d.platform + " / " + d.name + " " + why;
            continue;
        }
        if (!named && !only_oclgrind && implementation_of(d) == ClImplementation::oclgrind)
            continue;
        candidates.push_back(i);
    }
    if (candidates.empty()) {
        if (named && refused.empty())
            throw Error("device.platform '" + request.platform +
                        "' matches no OpenCL platform; there are: " + platform_list(devices));
        throw Error("no OpenCL device can run reel's kernels" +
                    (refused.empty() ? std::string() : ": " + refused) +
                    "; devices: " + describe_device_list(devices));
    }

    const std::string of_platform =
        named ? " of device.platform '" + request.platform + "'" : std::string();
    const bool any = request.type == DeviceType::any;
    const std::string first_of_type =
        "the first " + (any ? std::string() : std::string(to_string(request.type)) + " ") +
        "device";
    for (std::size_t i : candidates) {
        const DeviceDescription& d = devices[i];
        if (!any && !(request.type == DeviceType::gpu ? d.is_gpu : d.is_cpu)) continue;
        if (named) return {i, first_of_type + of_platform, ""};
        if (only_oclgrind) return {i, "Oclgrind is the only platform (the oclgrind wrapper)", ""};
        return {i, any ? why_first(d) : first_of_type, ""};
    }
    const DeviceDescription& first = devices[candidates.front()];
    return {candidates.front(), "the first usable device" + of_platform,
            std::string("no OpenCL ") + to_string(request.type) + " device" +
                (named ? " on platform '" + request.platform + "'" : "") + "; using " +
                first.platform + " / " + first.name + " instead"};
}

}  // namespace reel
