#include "bvh/builder.h"

#include "bvh/binned_cpu_builder.h"
#include "bvh/builder_adapters.h"
#include "bvh/gpu_builder.h"
#include "bvh/lbvh_builder.h"
#include "bvh/sweep_builder.h"
#include "kernels/host/error.h"
#ifdef REEL_WITH_EMBREE
#include "bvh/embree_builder.h"
#endif

namespace reel {
namespace {

// The host builders by name; null for a name that is not one.
std::unique_ptr<Builder> make_host_builder(const std::string& name, const BuildSettings& settings) {
    if (name == "binned-cpu") return std::make_unique<BinnedCpuBuilder>(settings);
    if (name == "sweep") return std::make_unique<SweepBuilder>(settings);
#ifdef REEL_WITH_EMBREE
    if (name == "embree")
        return std::make_unique<EmbreeBuilder>(settings, EmbreeBuilder::Quality::high);
    if (name == "embree-medium")
        return std::make_unique<EmbreeBuilder>(settings, EmbreeBuilder::Quality::medium);
    if (name == "embree-low")
        return std::make_unique<EmbreeBuilder>(settings, EmbreeBuilder::Quality::low);
#endif
    return nullptr;
}

[[noreturn]] void throw_unknown_builder(const std::string& name) {
    std::string known;
    for (const auto& n : builder_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown builder '" + name + "' (known: " + known + ")");
}

}  // namespace

std::vector<std::string> builder_names() {
    std::vector<std::string> names = {kDeviceBuilder, kLbvhBuilder, "binned-cpu", "sweep"};
#ifdef REEL_WITH_EMBREE
    names.push_back("embree");
    names.push_back("embree-medium");
    names.push_back("embree-low");
#endif
    return names;
}

bool builder_needs_device(const std::string& name) {
    return name == kDeviceBuilder || name == kLbvhBuilder;
}

std::unique_ptr<Builder> make_builder(const std::string& name, const BuildSettings& settings,
                                      ClContext* cl) {
    if (builder_needs_device(name)) {
        if (!cl) throw InternalError("make_builder(" + name + ") needs an OpenCL context");
        return std::make_unique<DownloadingBuilder>(*cl, make_device_builder(name, settings, *cl));
    }
    if (auto host = make_host_builder(name, settings)) return host;
    throw_unknown_builder(name);
}

std::unique_ptr<DeviceBuilder> make_device_builder(const std::string& name,
                                                   const BuildSettings& settings, ClContext& cl) {
    if (name == kDeviceBuilder) return std::make_unique<GpuBuilder>(cl, settings);
    if (name == kLbvhBuilder) return std::make_unique<LbvhBuilder>(cl, settings);
    if (auto host = make_host_builder(name, settings))
        return std::make_unique<UploadingBuilder>(cl, std::move(host), settings);
    throw_unknown_builder(name);
}

}  // namespace reel
