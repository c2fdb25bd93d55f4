#pragma once
// Scenes of real meshes at scale, for `reel bench scale --instance`: copies of the given meshes
// (scanned models, say) at seeded random rotations, scales and positions until the scene holds
// the asked-for triangle count. Sphere fields are kind to a binned builder (equal, compact,
// evenly spread primitives); real meshes bring long thin triangles, dense and empty regions
// and overlapping instances, which is what a user's scene looks like.

#include <cstdint>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

// At least `triangles` triangles (whole instances: at most one mesh more), the same for the
// same meshes, count and seed on every machine (its own integer-to-float mapping, not
// std::uniform_real_distribution, whose results the standard leaves to the library). Each
// mesh is centred and scaled to a unit bounding-box diagonal, then placed at scale 0.5-2 with
// a uniformly random rotation in a cube holding about one instance per unit volume. Instances
// cycle through the meshes in order. Empty `meshes` or a mesh without triangles: no scene.
std::vector<Triangle> instanced_mesh_scene(const std::vector<std::vector<Triangle>>& meshes,
                                           long long triangles, std::uint32_t seed = 1);

}  // namespace reel
