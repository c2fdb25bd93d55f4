#pragma once
// One kernel of one program, compiled once per -D string and kept: the trace kernels are
// specialised per frame (features, traversal, pixel mapping). ClContext caches the programs;
// this keeps the cl::Kernel objects, whose arguments every launch sets anew.

#include <map>
#include <string>

#include "kernels/host/context.h"

namespace reel {

class KernelVariants {
  public:
    KernelVariants(ClContext& cl, std::string path, std::string name)
        : cl_(cl), path_(std::move(path)), name_(std::move(name)) {}

    // The kernel built with `defines`, compiled on first use (throws ClBuildError like
    // ClContext::kernel).
    cl::Kernel& get(const std::string& defines) {
        auto it = kernels_.find(defines);
        if (it == kernels_.end())
            it = kernels_.emplace(defines, cl_.kernel(path_, name_, defines)).first;
        return it->second;
    }

  private:
    ClContext& cl_;
    std::string path_, name_;
    std::map<std::string, cl::Kernel> kernels_;
};

}  // namespace reel
