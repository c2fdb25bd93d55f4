#pragma once
// The kernels/ tree compiled into the binary (see kernels/CMakeLists.txt).

#include <span>
#include <string_view>

namespace reel {

struct EmbeddedKernelFile {
    std::string_view path;  // relative to kernels/, e.g. "build/gpu_builder.cl"
    std::string_view text;
};

std::span<const EmbeddedKernelFile> embedded_kernel_files();

}  // namespace reel
