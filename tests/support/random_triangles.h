#pragma once
// A random triangle soup for the device tests (tests/bvh's device builder, tests/kernels/host's
// kernels), which feed one input to two implementations and compare them, so they need no
// stored results. Unlike tests/bvh/bvh_fixtures.h's random_soup, it draws with
// std::uniform_real_distribution, whose numbers differ between standard libraries: fine here,
// and kept so that these tests build exactly the trees they always have.

#include <random>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel::test {

// n triangles, each vertex within `size` of a centre uniform in [-extent, extent]^3.
inline std::vector<Triangle> random_triangles(int n, unsigned seed, float extent = 100.0f,
                                              float size = 1.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-extent, extent), off(-size, size);
    std::vector<Triangle> tris(n);
    for (auto& t : tris) {
        const float cx = pos(rng), cy = pos(rng), cz = pos(rng);
        t.v0 = {cx + off(rng), cy + off(rng), cz + off(rng), 0};
        t.v1 = {cx + off(rng), cy + off(rng), cz + off(rng), 0};
        t.v2 = {cx + off(rng), cy + off(rng), cz + off(rng), 0};
    }
    return tris;
}

}  // namespace reel::test
