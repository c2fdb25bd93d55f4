#pragma once
// --device and --platform, the command-line form of the job's device.type and device.platform,
// for every command that opens an OpenCL device.

#include <CLI/CLI.hpp>
#include <string>

namespace reel {

inline void add_device_options(CLI::App* cmd, std::string& type, std::string& platform,
                               const std::string& what = "") {
    cmd->add_option("--device", type, "device.type" + what + ": gpu, cpu or any")
        ->check(CLI::IsMember({"gpu", "cpu", "any"}))
        ->capture_default_str();
    cmd->add_option("--platform", platform,
                    "device.platform" + what +
                        ": part of an OpenCL platform's name, vendor or ICD file (pocl, "
                        "rusticl, oclgrind); default: reel's order (reel devices)");
}

}  // namespace reel
