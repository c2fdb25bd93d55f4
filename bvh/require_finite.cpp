// require_finite() of bvh/builder.h, in its own file so that the reference builders and their
// tests link without the rest of builder.cpp.
#include <string>

#include "bvh/builder.h"
#include "kernels/host/error.h"
#include "kernels/shared/aabb.h"

namespace reel {

void require_finite(std::span<const Triangle> triangles) {
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        if (!triangle_is_finite(triangles[i]))
            throw Error("triangle " + std::to_string(i) + " has a non-finite vertex (nan or inf)");
    }
}

}  // namespace reel
