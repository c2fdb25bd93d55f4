#pragma once
// The triangles of a glTF scene, prepared once and evaluated per pose.
//
// prepare() gathers every mesh primitive that the shown scene instantiates (a mesh used by
// several nodes is read once), the node tree and the skins. evaluate() then does only the
// per-frame work for a pose: morph (POSITION and NORMAL deltas at the node's or mesh's
// weights), skin (glTF 2.0 section 3.7.3, see gltf_skin.h) or place rigidly by the node's
// global transform, and write the triangle soup with one material id per triangle and, where
// the scene has them, 3 vertex normals and 3 UVs per triangle. The data is laid out so that a
// device kernel could take over evaluate(): static per-primitive arrays plus per-frame joint
// matrices, node matrices and morph weights.
//
// Normals go through the inverse transpose of the (blended) transform and are renormalised.
// A primitive without NORMAL in a scene that has normals gets flat normals (the spec's rule).
// Where a transform mirrors (negative determinant) a triangle's winding is reversed, so front
// faces stay front; for skinned vertices the first vertex's blended matrix decides.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "sequences/frame_scene.h"
#include "sequences/gltf_mesh.h"
#include "sequences/gltf_node_tree.h"
#include "sequences/gltf_primitive.h"
#include "sequences/gltf_skin.h"

namespace reel {

// One node of the shown scene that instantiates a mesh.
struct GltfMeshInstance {
    int node = -1;
    int mesh = -1;
    int skin = -1;                        // -1: rigid, placed by the node's global transform
    std::vector<double> default_weights;  // the mesh's morph weights
    std::size_t first_primitive = 0;      // into GltfGeometry::primitives()
    std::size_t primitive_count = 0;
};

class GltfGeometry {
  public:
    // `scene` is a glTF scene index, or -1 for the default scene. Errors are reel::Error
    // naming the file (and the mesh, primitive, node or skin).
    static GltfGeometry prepare(const GltfDocument& doc, int scene = -1);

    const GltfNodeTree& tree() const { return tree_; }
    const std::vector<GltfSkin>& skins() const { return skins_; }
    const std::vector<GltfPrimitiveData>& primitives() const { return primitives_; }
    const std::vector<GltfMeshInstance>& instances() const { return instances_; }

    // The same every frame: topology never changes with the pose.
    std::size_t triangle_count() const { return triangle_count_; }
    // Some instanced primitive has NORMAL (then every triangle gets vertex normals) / TEXCOORD_0.
    bool has_normals() const { return has_normals_; }
    bool has_uvs() const { return has_uvs_; }
    // The material id of primitives without a material: the glTF material count, i.e. the
    // default material that gltf_materials.h appends after the file's materials.
    std::uint32_t default_material_id() const { return default_material_id_; }

    // Replaces out.triangles, out.material_ids (glTF material indices, see
    // default_material_id()), out.normals and out.uvs (empty when the scene has none) with the
    // scene in `pose`; `globals` are tree().global_transforms(pose.local_transforms).
    void evaluate(const GltfPose& pose, const std::vector<glm::dmat4>& globals,
                  FrameScene& out) const;

    // Just the world-space triangles in `pose`.
    std::vector<Triangle> triangles(const GltfPose& pose) const;

  private:
    GltfNodeTree tree_;
    std::vector<GltfSkin> skins_;
    std::vector<GltfPrimitiveData> primitives_;
    std::vector<GltfMeshInstance> instances_;
    std::size_t triangle_count_ = 0;
    bool has_normals_ = false;
    bool has_uvs_ = false;
    std::uint32_t default_material_id_ = 0;
};

}  // namespace reel
