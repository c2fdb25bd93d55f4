#include "bvh/lbvh_launch_plan.h"

#include <algorithm>
#include <bit>

namespace reel {

int lbvh_level_limit(int n, int max_depth) {
    const int deepest_split = REEL_LBVH_CODE_BITS + std::bit_width(static_cast<unsigned>(n - 1));
    return std::min(max_depth - 1, deepest_split) + 1;  // depths 0..max_depth - 1
}

LbvhLaunches lbvh_launches(int levels) {
    LbvhLaunches l;
    l.sort = kLbvhSortPasses * kLbvhLaunchesPerSortPass;
    l.hierarchy = 1 + kLbvhLaunchesPerHierarchyLevel * std::max(0, levels - 1);
    l.summarize = l.place = levels;
    return l;
}

}  // namespace reel
