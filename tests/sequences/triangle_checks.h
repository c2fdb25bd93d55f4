#pragma once
// Geometry checks of the sequences tests: the bounds and areas of loaded triangles, in double.

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel::test {

struct Bounds {
    double lo[3] = {INFINITY, INFINITY, INFINITY};
    double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double extent(int axis) const { return hi[axis] - lo[axis]; }
    double centre(int axis) const { return 0.5 * (hi[axis] + lo[axis]); }
    double max_extent() const { return std::max({extent(0), extent(1), extent(2)}); }
};

inline Bounds bounds_of(const std::vector<Triangle>& tris) {
    Bounds b;
    for (const Triangle& t : tris) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            const double p[3] = {v.x, v.y, v.z};
            for (int a = 0; a < 3; ++a) {
                b.lo[a] = std::min(b.lo[a], p[a]);
                b.hi[a] = std::max(b.hi[a], p[a]);
            }
        }
    }
    return b;
}

// Twice the area, in double from the float vertices.
inline double double_area(const Triangle& t) {
    const double e1[3] = {double(t.v1.x) - t.v0.x, double(t.v1.y) - t.v0.y,
                          double(t.v1.z) - t.v0.z};
    const double e2[3] = {double(t.v2.x) - t.v0.x, double(t.v2.y) - t.v0.y,
                          double(t.v2.z) - t.v0.z};
    const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

}  // namespace reel::test
