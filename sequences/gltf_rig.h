#pragma once
// A glTF scene's geometry as a rig (sequences/rig.h): GltfGeometry's primitives and mesh
// instances become pieces, and a GltfPose becomes the per-frame matrices and weights. The
// device then computes what GltfGeometry::evaluate() computes on the host (morph, skin or
// place, mirror-aware winding, flat-normal fallback), in float rather than double.
//
// Matrix slots: instance i's node transform is slot i; then, skin by skin, one slot per joint
// (global(joint) * inverseBind). Weight slots: per instance, as many as its mesh's primitives
// have morph targets, the node's weights (or the mesh's defaults) padded with zeros.

#include "sequences/gltf_geometry.h"
#include "sequences/rig.h"

namespace reel {

Rig make_gltf_rig(const GltfGeometry& geometry);

// The pose for make_gltf_rig(geometry); `globals` are the tree's global transforms of `pose`.
RigPose gltf_rig_pose(const GltfGeometry& geometry, const GltfPose& pose,
                      const std::vector<glm::dmat4>& globals);

}  // namespace reel
