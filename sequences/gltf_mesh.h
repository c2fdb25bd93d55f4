#pragma once
// Triangle geometry of a glTF 2.0 file (.gltf or .glb, tinygltf 2.7).
//
// Loading (GltfDocument) is kept apart from evaluation (gltf_triangles with a GltfPose), so
// animation can evaluate one parsed document at many times by changing only the pose.
//
// Evaluation walks the node hierarchy of the document's scene (the default scene, else scene
// 0, else every root node when the file has no scenes), composing each node's matrix or
// T * R * S in double precision, and emits every primitive of every mesh instance: modes
// TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (points and lines are skipped), indexed or not,
// with morph targets applied at the pose's weights and skinned meshes deformed by their joints
// in the pose (GltfGeometry in gltf_geometry.h does the work; animation is gltf_animation.h).
// Where a world transform mirrors (negative determinant), each triangle's winding is reversed
// so front faces stay front.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "kernels/shared/primitive.h"

namespace tinygltf {
class Model;
}

namespace reel {

// A parsed glTF file. Images are kept encoded (tinygltf::Image::as_is, the file's bytes in
// Image::image); gltf_materials.h decodes the ones it needs.
class GltfDocument {
  public:
    // Parses `path` as glTF-Binary (.glb) or JSON glTF (.gltf), chosen by extension.
    // Errors are reel::Error naming the file, with tinygltf's message on one line; tinygltf's
    // warnings are appended to `warnings` when it is not null.
    static GltfDocument load(const std::string& path, std::vector<std::string>* warnings = nullptr);

    GltfDocument(GltfDocument&&) noexcept;
    GltfDocument& operator=(GltfDocument&&) noexcept;
    ~GltfDocument();

    const tinygltf::Model& model() const { return *model_; }
    const std::string& path() const { return path_; }
    // The scene shown: the default scene, else 0; -1 when the file has no scenes.
    int scene_index() const;

  private:
    GltfDocument(std::string path, std::unique_ptr<tinygltf::Model> model);

    std::string path_;
    std::unique_ptr<tinygltf::Model> model_;
};

// The scene that `selector` (a job's gltf_scene) names: a scene whose name equals it, else a
// decimal index. Otherwise a reel::Error naming the file and listing the scenes
// ("0 'Day', 1 (unnamed)"), like find_gltf_animation: the user sees what to pick instead.
int find_gltf_scene(const GltfDocument& doc, const std::string& selector);

// The name of each scene of the file, indexed like its scenes ("" for an unnamed one), for
// `reel info`, which lists the scenes a job can choose from.
std::vector<std::string> gltf_scene_names(const GltfDocument& doc);

// What animation changes, per node (indexed like the document's nodes).
struct GltfPose {
    std::vector<glm::dmat4> local_transforms;        // the node's transform in its parent
    std::vector<std::vector<double>> morph_weights;  // empty: the mesh's default weights
};

// The file's static pose: each node's matrix (or T * R * S) and its own morph weights.
GltfPose gltf_rest_pose(const GltfDocument& doc);

// The triangle soup of the document's scene in `pose`, in world space.
std::vector<Triangle> gltf_triangles(const GltfDocument& doc, const GltfPose& pose);

// Converts a primitive's vertex order to a triangle list (glTF 2.0 section 3.7.2.1):
// TRIANGLES as is (a count not divisible by 3 is an error), TRIANGLE_STRIP to n - 2 triangles
// (v[i], v[i+1+i%2], v[i+2-i%2]), TRIANGLE_FAN to n - 2 triangles (v[i+1], v[i+2], v[0]).
// Other modes (points, lines) give an empty list. Errors are reel::Error.
std::vector<std::uint32_t> triangle_list_indices(int mode, const std::vector<std::uint32_t>& order);

// load + rest pose + triangles: the static geometry of a glTF file; no triangles is an error.
std::vector<Triangle> load_gltf_triangles(const std::string& path,
                                          std::vector<std::string>* warnings = nullptr);

}  // namespace reel
