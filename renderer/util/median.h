#pragma once
// The median of repeated timings: what `reel bvh` and `reel bench` report, being robust to
// the odd run that a shared machine slows down.

#include <algorithm>
#include <vector>

namespace reel {

inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace reel
