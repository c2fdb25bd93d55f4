#include "renderer/bench/tree_error.h"

#include <cmath>
#include <string>

#include "kernels/host/error.h"

namespace reel {

double hit_mismatch(std::span<const int> prims, std::span<const int> reference) {
    if (prims.size() != reference.size())
        throw InternalError("hit mismatch: " + std::to_string(prims.size()) + " rays against " +
                            std::to_string(reference.size()) + " reference rays");
    if (prims.empty()) return 0;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < prims.size(); ++i) differ += prims[i] != reference[i];
    return static_cast<double>(differ) / static_cast<double>(prims.size());
}

double rgb_rmse(const Image& image, const Image& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("image error: " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " against a " + std::to_string(reference.width) +
                    "x" + std::to_string(reference.height) + " reference");
    const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
    if (pixels == 0) return 0;
    auto finite = [](float v) { return std::isfinite(v) ? double(v) : 0.0; };
    double sum = 0;
    for (std::size_t p = 0; p < pixels; ++p)
        for (std::size_t c = 0; c < 3; ++c) {
            const double d = finite(image.rgba[4 * p + c]) - finite(reference.rgba[4 * p + c]);
            sum += d * d;
        }
    return std::sqrt(sum / static_cast<double>(3 * pixels));
}

}  // namespace reel
