#include "bvh/builder.h"

#include "bvh/binned_cpu_builder.h"
#include "bvh/gpu_builder.h"
#include "bvh/sweep_builder.h"
#include "kernels/host/error.h"
#ifdef REEL_WITH_EMBREE
#include "bvh/embree_builder.h"
#endif

namespace reel {

std::vector<std::string> builder_names() {
    std::vector<std::string> names = {"gpu", "binned-cpu", "sweep"};
#ifdef REEL_WITH_EMBREE
    names.push_back("embree");
    names.push_back("embree-medium");
#endif
    return names;
}

std::unique_ptr<Builder> make_builder(const std::string& name, const BuildSettings& settings,
                                      ClContext* cl) {
    if (name == "gpu") {
        if (!cl) throw InternalError("make_builder(gpu) needs an OpenCL context");
        return std::make_unique<GpuBuilder>(*cl, settings);
    }
    if (name == "binned-cpu") return std::make_unique<BinnedCpuBuilder>(settings);
    if (name == "sweep") return std::make_unique<SweepBuilder>(settings);
#ifdef REEL_WITH_EMBREE
    if (name == "embree")
        return std::make_unique<EmbreeBuilder>(settings, EmbreeBuilder::Quality::high);
    if (name == "embree-medium")
        return std::make_unique<EmbreeBuilder>(settings, EmbreeBuilder::Quality::medium);
#endif
    std::string known;
    for (const auto& n : builder_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown builder '" + name + "' (known: " + known + ")");
}

}  // namespace reel
