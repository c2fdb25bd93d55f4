#pragma once
// glTF 2.0 animations (section 3.11): listing them, choosing one by index or name, and sampling
// it into a GltfPose at any time (keyframe interpolation is gltf_keyframes.h). Only the chosen
// animation applies; nodes it does not target keep their rest transform, and times outside
// the keyframes clamp to the first or last one.

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "sequences/gltf_keyframes.h"
#include "sequences/gltf_mesh.h"

namespace reel {

enum class GltfTargetPath { translation, rotation, scale, weights };

// "translation", "rotation", "scale", "weights".
const char* to_string(GltfTargetPath path);

struct GltfChannelInfo {
    int node = -1;  // target node; -1 when the channel has none (it is then ignored)
    GltfTargetPath path = GltfTargetPath::translation;
    GltfInterpolation interpolation = GltfInterpolation::linear;
    int sampler = -1;  // index into the animation's samplers
};

struct GltfAnimationInfo {
    int index = -1;
    std::string name;         // may be empty
    double duration_s = 0.0;  // the largest input time of the animation's channel samplers
    std::vector<GltfChannelInfo> channels;
};

// Every animation of the file, for `reel info` and error messages. Reads the input (time)
// accessors; output values are only checked by GltfAnimation::prepare.
std::vector<GltfAnimationInfo> gltf_animations(const GltfDocument& doc);

// The animation that `selector` names: an animation whose name equals it, else a decimal index.
// Otherwise a reel::Error naming the file and listing the animations ("0 'Step Scale', ...").
int find_gltf_animation(const GltfDocument& doc, const std::string& selector);

// A node's rest transform as translation, rotation and scale (the parts channels replace).
struct GltfTrs {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // glm order (w, x, y, z); unit length
    glm::dvec3 scale{1.0};
    glm::dmat4 matrix() const;  // T * R * S
};

// One animation, its samplers read into memory and checked: input and output counts agree,
// times do not decrease, values are finite, each path has the right accessor type. Errors are
// reel::Error naming the file, the animation and the channel.
class GltfAnimation {
  public:
    // Channels without a target node are skipped with a warning (appended when not null).
    static GltfAnimation prepare(const GltfDocument& doc, int index,
                                 std::vector<std::string>* warnings = nullptr);

    const GltfAnimationInfo& info() const { return info_; }
    int index() const { return info_.index; }
    const std::string& name() const { return info_.name; }
    double duration_s() const { return info_.duration_s; }
    // Indexed like info().channels.
    const std::vector<GltfKeyframes>& keyframes() const { return keyframes_; }

    // Writes this animation's channels at `time_s` into `pose`, which holds the rest pose (or
    // any pose: nodes and weights the animation does not target are left as they are).
    void apply(double time_s, GltfPose& pose) const;

  private:
    struct AnimatedNode {
        int node = -1;
        GltfTrs rest;
    };

    GltfAnimationInfo info_;
    std::vector<GltfKeyframes> keyframes_;
    std::vector<AnimatedNode> nodes_;  // each TRS-animated node once
    std::vector<int> channel_node_;    // per channel: index into nodes_, -1 for weights
};

// The pose of `animation` at `time_s`: the document's rest pose with the animation applied.
// A null animation gives the rest pose.
GltfPose gltf_pose_at(const GltfDocument& doc, const GltfAnimation* animation, double time_s);

}  // namespace reel
