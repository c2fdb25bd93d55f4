#include <cstdio>
#include <memory>

#include "kernels/host/context.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/device_options.h"

namespace reel {
namespace {

struct DevicesOptions {
    std::string device = "any";
    std::string platform;
};

void print_device(const DeviceDescription& d, std::size_t index, bool chosen) {
    std::printf("  %s [%zu] %s\n", chosen ? "*" : " ", index, d.name.c_str());
    std::printf(
        "      type %s, %u compute units, %.1f GiB global, %llu KiB local, "
        "max work-group %zu\n",
        d.is_gpu && d.is_cpu ? "gpu+cpu"
        : d.is_gpu           ? "gpu"
        : d.is_cpu           ? "cpu"
                             : "other",
        d.compute_units, static_cast<double>(d.global_mem_bytes) / (1024.0 * 1024.0 * 1024.0),
        d.local_mem_bytes / 1024, d.max_work_group_size);
    std::printf("      %s, %s, driver %s%s\n", d.version.c_str(), d.opencl_c_version.c_str(),
                d.driver_version.c_str(),
                d.correctly_rounded_divide_sqrt ? ", correctly rounded divide" : "");
    if (const std::string why = unusable_reason(d); !why.empty())
        std::printf("      cannot run reel: %s\n", why.c_str());
    else if (implementation_of(d) == ClImplementation::oclgrind)
        std::printf("      a simulator: used only when named (--platform oclgrind)\n");
}

}  // namespace

void add_devices_command(CLI::App& app, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "devices", "List OpenCL platforms and devices and the one reel would pick, and why");
    auto o = std::make_shared<DevicesOptions>();
    add_device_options(cmd, o->device, o->platform, " to resolve");
    cmd->callback([o, &exit_code] {
        const std::vector<ClPlatformEntry> platforms = enumerate_cl_platforms();
        const DeviceChoice choice =
            choose_cl_device(platforms, DeviceRequest(parse_device_type(o->device), o->platform));
        std::size_t index = 0;
        for (const ClPlatformEntry& p : platforms) {
            const DeviceDescription& pd = p.platform;
            std::printf("platform: %s (%s%s%s)\n", pd.platform.c_str(), pd.vendor.c_str(),
                        pd.icd_file.empty() ? "" : ", ", pd.icd_file.c_str());
            if (p.devices.empty()) std::printf("    no devices\n");
            for (const ClDeviceEntry& e : p.devices) {
                print_device(e.description, index, index == choice.index);
                ++index;
            }
        }
        const DeviceDescription& chosen = device_at(platforms, choice.index).description;
        std::printf("reel would use [%zu] %s / %s: %s\n", choice.index, chosen.platform.c_str(),
                    chosen.name.c_str(), choice.reason.c_str());
        if (!choice.warning.empty()) std::fprintf(stderr, "warning: %s\n", choice.warning.c_str());
        exit_code = 0;
    });
}

}  // namespace reel
