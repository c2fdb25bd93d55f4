#include "renderer/cli/commands.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "kernels/host/context.h"

namespace reel {

void add_devices_command(CLI::App& app, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "devices", "List OpenCL platforms and devices and the one reel would pick");
    auto requested_ptr = std::make_shared<std::string>("gpu");
    cmd->add_option("--type", *requested_ptr, "device.type to resolve: gpu, cpu or any")
        ->capture_default_str()
        ->check(CLI::IsMember({"gpu", "cpu", "any"}));
    cmd->callback([requested_ptr, &exit_code] {
        const std::string& requested = *requested_ptr;
        const std::vector<ClDeviceEntry> entries = enumerate_cl_devices();
        std::vector<DeviceDescription> descriptions;
        for (const auto& e : entries) descriptions.push_back(e.description);
        const char* env = std::getenv("REEL_DEVICE");
        const DeviceChoice choice =
            choose_device(descriptions, parse_device_type(requested),
                          env ? std::optional<std::string>(env) : std::nullopt);
        std::string last_platform;
        for (std::size_t i = 0; i < descriptions.size(); ++i) {
            const DeviceDescription& d = descriptions[i];
            if (d.platform != last_platform) {
                std::printf("platform: %s\n", d.platform.c_str());
                last_platform = d.platform;
            }
            std::printf("  %s [%zu] %s\n", i == choice.index ? "*" : " ", i, d.name.c_str());
            std::printf("      type %s, %u compute units, %.1f GiB global, %llu KiB local, "
                        "max work-group %zu\n",
                        d.is_gpu ? "gpu" : d.is_cpu ? "cpu" : "other", d.compute_units,
                        static_cast<double>(d.global_mem_bytes) / (1024.0 * 1024.0 * 1024.0),
                        d.local_mem_bytes / 1024, d.max_work_group_size);
            std::printf("      %s, %s, driver %s%s\n", d.version.c_str(),
                        d.opencl_c_version.c_str(), d.driver_version.c_str(),
                        d.correctly_rounded_divide_sqrt ? ", correctly rounded divide" : "");
        }
        std::printf("reel would use [%zu] %s (device.type %s%s)\n", choice.index,
                    descriptions[choice.index].name.c_str(), requested.c_str(),
                    env && *env ? (std::string(", REEL_DEVICE=") + env).c_str() : "");
        if (!choice.warning.empty()) std::fprintf(stderr, "warning: %s\n", choice.warning.c_str());
        exit_code = 0;
    });
}

}  // namespace reel
