#include "bvh/build_settings.h"

#include <algorithm>
#include <cmath>

#include "kernels/host/error.h"

namespace reel {
namespace {

void require_range(const char* key, int value, int lo, int hi) {
    if (value < lo || value > hi)
        throw Error::about_key(std::string("bvh.") + key, "must be " + std::to_string(lo) + ".." +
                                                              std::to_string(hi) + " (got " +
                                                              std::to_string(value) + ")");
}

void require_positive(const char* key, float value) {
    if (!(value > 0.0f) || !std::isfinite(value))
        throw Error::about_key(std::string("bvh.") + key, "must be a positive finite number (got " +
                                                              std::to_string(value) + ")");
}

}  // namespace

void BuildSettings::validate() const {
    require_range("bins", bins, 4, REEL_SETTINGS_BINS_LIMIT);
    require_range("leaf_size", leaf_size, 1, 64);
    require_range("max_leaf_size", max_leaf_size, leaf_size, 1024);
    require_positive("k_traversal", k_traversal);
    require_positive("k_intersect", k_intersect);
    require_range("small_threshold", small_threshold, leaf_size + 1, 4096);
    require_range("large_threshold", large_threshold, small_threshold, 1 << 30);
    require_range("max_depth", max_depth, 8, REEL_MAX_DEPTH_LIMIT);
    require_range("top_bins", top_bins, 4, REEL_SETTINGS_BINS_LIMIT);
    require_range("top_bins_threshold", top_bins_threshold, 0, 1 << 30);
}

int BuildSettings::subtree_bins_max() const {
    // bins_for_count() grows with the count, and jumps to top_bins above top_bins_threshold.
    const BuildParams p = to_params();
    const int largest = std::max(1, small_threshold - 1);
    const int below_top = std::min(largest, top_bins_threshold);
    return std::max(bins_for_count(below_top, p), bins_for_count(largest, p));
}

BuildParams BuildSettings::to_params() const {
    return BuildParams{bins,
                       leaf_size,
                       max_leaf_size,
                       max_depth,
                       k_traversal,
                       k_intersect,
                       large_threshold,
                       small_threshold,
                       top_bins,
                       top_bins_threshold,
                       0,
                       0};
}

}  // namespace reel
