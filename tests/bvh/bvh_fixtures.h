#pragma once
// Test inputs for the reference builders and validation, generated in the tests (no
// dependency on sequences/): random and hard-case triangle soups and a hand-built tree.
// Deterministic on every platform: a fixed-seed mt19937 turned into floats by hand, since
// std::uniform_real_distribution differs between standard libraries.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "kernels/shared/primitive.h"

namespace reel::test {

inline Triangle make_triangle(float ax, float ay, float az, float bx, float by, float bz, float cx,
                              float cy, float cz) {
    return Triangle{{ax, ay, az, 0.0f}, {bx, by, bz, 0.0f}, {cx, cy, cz, 0.0f}};
}

class Rng {
  public:
    explicit Rng(std::uint32_t seed) : engine_(seed) {}
    // Uniform in [0, 1), 24 random bits.
    float unit() { return static_cast<float>(engine_() >> 8) * 0x1p-24f; }
    float range(float lo, float hi) { return lo + (hi - lo) * unit(); }

  private:
    std::mt19937 engine_;
};

// n triangles with vertices within `size` of a centre uniform in [-extent, extent]^3, shifted
// by `offset` on every axis.
inline std::vector<Triangle> random_soup(int n, std::uint32_t seed, float extent = 1.0f,
                                         float size = 0.05f, float offset = 0.0f) {
    Rng rng(seed);
    std::vector<Triangle> tris;
    tris.reserve(n);
    for (int i = 0; i < n; ++i) {
        float c[3];
        for (float& x : c) x = offset + rng.range(-extent, extent);
        float v[9];
        for (int k = 0; k < 9; ++k) v[k] = c[k % 3] + rng.range(-size, size);
        tris.push_back(make_triangle(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]));
    }
    return tris;
}

// Every hard case by name; builder tests run each through validate().
inline std::vector<std::string> hard_case_names() {
    return {"two",          "three",       "identical",  "same_centroid", "same_centroid_offset",
            "planar",       "axis_planes", "points",     "one_point",     "collinear",
            "needles",      "spread_1e7",  "offset_1e7", "tiny_1e-7",     "mixed_scales",
            "extreme_1e30", "denormal",    "soup_255",   "soup_256",      "soup_257",
            "soup_1000",    "soup_10000"};
}

// A hard case's name as a test parameter name, which may hold only letters, digits and '_':
// "tiny_1e-7" -> "tiny_1em7".
inline std::string hard_case_test_name(std::string name) {
    std::replace(name.begin(), name.end(), '-', 'm');
    return name;
}

inline std::vector<Triangle> hard_case(const std::string& name) {
    Rng rng(1234);
    std::vector<Triangle> t;
    if (name == "two") return random_soup(2, 1);
    if (name == "three") return random_soup(3, 2);
    if (name == "identical") {
        // More copies than max_leaf_size: SAH cannot separate them, the median fallback must.
        t.assign(100, make_triangle(0, 0, 0, 1, 0, 0, 0, 1, 0));
    } else if (name == "same_centroid") {
        // Boxes of different sizes, all centred on the origin: every centroid is exactly 0.
        for (int i = 1; i <= 100; ++i) {
            const float e = 0.01f * static_cast<float>(i);
            t.push_back(make_triangle(-e, -e, -e, e, e, e, e * 0.5f, -e * 0.25f, 0.0f));
        }
    } else if (name == "same_centroid_offset") {
        // Centred on (1, 2, 3) with power-of-two extents, so the centroids are exact too.
        for (int i = 0; i < 64; ++i) {
            const float e = std::ldexp(1.0f, -(i % 16)) * (1 + i / 16);
            t.push_back(make_triangle(1 - e, 2 - e, 3 - e, 1 + e, 2 + e, 3 + e, 1, 2 + e, 3));
        }
    } else if (name == "planar") {
        for (int i = 0; i < 500; ++i) {
            const float x = rng.range(-1, 1), y = rng.range(-1, 1);
            t.push_back(make_triangle(x, y, 0, x + 0.03f, y, 0, x, y + 0.03f, 0));
        }
    } else if (name == "axis_planes") {
        // Axis-aligned quads split in two: flat boxes on every axis.
        for (int i = 0; i < 300; ++i) {
            const float a = rng.range(-1, 1), b = rng.range(-1, 1), c = rng.range(-1, 1);
            switch (i % 3) {
                case 0:
                    t.push_back(make_triangle(a, b, c, a, b + 0.1f, c, a, b, c + 0.1f));
                    break;
                case 1:
                    t.push_back(make_triangle(a, b, c, a + 0.1f, b, c, a, b, c + 0.1f));
                    break;
                default:
                    t.push_back(make_triangle(a, b, c, a + 0.1f, b, c, a, b + 0.1f, c));
                    break;
            }
        }
    } else if (name == "points") {
        // Zero-area triangles: all three vertices equal, at distinct points.
        for (int i = 0; i < 200; ++i) {
            const float x = rng.range(-1, 1), y = rng.range(-1, 1), z = rng.range(-1, 1);
            t.push_back(make_triangle(x, y, z, x, y, z, x, y, z));
        }
    } else if (name == "one_point") {
        // Every triangle on the same point: the root's area is 0.
        t.assign(50, make_triangle(0.5f, -2, 3, 0.5f, -2, 3, 0.5f, -2, 3));
    } else if (name == "collinear") {
        for (int i = 0; i < 200; ++i) {
            const float x = rng.range(-1, 1), y = rng.range(-1, 1), z = rng.range(-1, 1);
            const float d = rng.range(0.01f, 0.1f);
            t.push_back(
                make_triangle(x, y, z, x + d, y + d, z + d, x + 2 * d, y + 2 * d, z + 2 * d));
        }
    } else if (name == "needles") {
        // Long and thin along one axis each: boxes that overlap everything.
        for (int i = 0; i < 300; ++i) {
            float p[3] = {rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)};
            float q[3] = {p[0], p[1], p[2]};
            q[i % 3] += 10.0f;
            t.push_back(
                make_triangle(p[0], p[1], p[2], q[0], q[1], q[2], q[0] + 1e-4f, q[1], q[2]));
        }
    } else if (name == "spread_1e7") {
        return random_soup(500, 3, 1e7f, 1e5f);
    } else if (name == "offset_1e7") {
        // Unit triangles around 1e7, where a float step is 1: nearly degenerate boxes.
        return random_soup(500, 4, 100.0f, 1.0f, 1e7f);
    } else if (name == "tiny_1e-7") {
        return random_soup(500, 5, 1e-7f, 1e-9f);
    } else if (name == "mixed_scales") {
        t = random_soup(250, 6, 1e7f, 1e5f);
        const auto tiny = random_soup(250, 7, 1e-7f, 1e-9f);
        t.insert(t.end(), tiny.begin(), tiny.end());
    } else if (name == "extreme_1e30") {
        // Areas of 1e60: beyond float, fine in double.
        return random_soup(300, 8, 1e30f, 1e28f);
    } else if (name == "denormal") {
        return random_soup(200, 9, 1e-38f, 1e-40f);
    } else if (name.rfind("soup_", 0) == 0) {
        return random_soup(std::stoi(name.substr(5)), 10);
    }
    return t;
}

// Three triangles and a tree built by hand:
//   node 0: inner, box [0,2]x[0,1]x[0,1], children 1 and 2
//   node 1: leaf of triangles 0 and 1, box [0,1]^3 (both triangles span all of it)
//   node 2: leaf of triangle 2, box [1,2]x[0,1]x[0,1]
// Surface areas: 10, 6 and 6.
struct HandTree {
    std::vector<Triangle> triangles;
    Bvh bvh;
};

inline HandTree hand_tree() {
    HandTree h;
    h.triangles = {make_triangle(0, 0, 0, 1, 0, 0, 0, 1, 1),
                   make_triangle(0, 0, 0, 1, 1, 0, 1, 0, 1),
                   make_triangle(1, 0, 0, 2, 1, 0, 2, 0, 1)};
    h.bvh.nodes = {BvhNode{0, 0, 0, 1, 2, 1, 1, 0}, BvhNode{0, 0, 0, 0, 1, 1, 1, 2},
                   BvhNode{1, 0, 0, 2, 2, 1, 1, 1}};
    h.bvh.tri_indices = {0, 1, 2};
    return h;
}

}  // namespace reel::test
