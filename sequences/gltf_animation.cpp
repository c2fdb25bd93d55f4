#include "sequences/gltf_animation.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "kernels/host/error.h"
#include "sequences/gltf_accessor.h"

namespace reel {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw Error(FileLoc{file}, what);
}

std::string quoted_name(const tinygltf::Animation& a, int index) {
    return std::to_string(index) + (a.name.empty() ? " (unnamed)" : " '" + a.name + "'");
}

bool parse_path(const std::string& s, GltfTargetPath& path) {
    if (s == "translation")
        path = GltfTargetPath::translation;
    else if (s == "rotation")
        path = GltfTargetPath::rotation;
    else if (s == "scale")
        path = GltfTargetPath::scale;
    else if (s == "weights")
        path = GltfTargetPath::weights;
    else
        return false;
    return true;
}

bool parse_interpolation(const std::string& s, GltfInterpolation& interpolation) {
    if (s == "STEP")
        interpolation = GltfInterpolation::step;
    else if (s == "LINEAR" || s.empty())
        interpolation = GltfInterpolation::linear;
    else if (s == "CUBICSPLINE")
        interpolation = GltfInterpolation::cubic_spline;
    else
        return false;
    return true;
}

// The rest TRS of a node. A matrix is split into T, R and S; glTF forbids matrices on animated
// nodes (section 3.11), so this only serves files that break that rule.
GltfTrs node_trs(const tinygltf::Node& node) {
    GltfTrs trs;
    if (node.matrix.size() == 16) {
        const glm::dmat4 m = glm::make_mat4(node.matrix.data());
        trs.translation = glm::dvec3(m[3]);
        glm::dmat3 r(m);
        for (int c = 0; c < 3; ++c) trs.scale[c] = glm::length(r[c]);
        if (glm::determinant(r) < 0.0) trs.scale.x = -trs.scale.x;
        for (int c = 0; c < 3; ++c) {
            if (trs.scale[c] != 0.0) r[c] /= trs.scale[c];
        }
        trs.rotation = glm::normalize(glm::quat_cast(r));
        return trs;
    }
    if (node.translation.size() == 3) trs.translation = glm::make_vec3(node.translation.data());
    if (node.rotation.size() == 4) {
        const std::vector<double>& q = node.rotation;  // glTF order: x, y, z, w
        trs.rotation = glm::dquat(q[3], q[0], q[1], q[2]);
        if (glm::length(trs.rotation) > 0.0) trs.rotation = glm::normalize(trs.rotation);
    }
    if (node.scale.size() == 3) trs.scale = glm::make_vec3(node.scale.data());
    return trs;
}

// The number of morph targets of the mesh that `node` instantiates, or -1 without a mesh.
int morph_target_count(const tinygltf::Model& model, int node) {
    const int mesh = model.nodes[node].mesh;
    if (mesh < 0 || mesh >= static_cast<int>(model.meshes.size())) return -1;
    const tinygltf::Mesh& m = model.meshes[mesh];
    if (!m.primitives.empty()) return static_cast<int>(m.primitives[0].targets.size());
    return static_cast<int>(m.weights.size());
}

std::vector<double> read_times(const tinygltf::Model& model, int accessor, const std::string& file,
                               const std::string& where) {
    const AccessorFloats input = read_accessor_floats(model, accessor, file);
    if (input.components != 1) fail(file, where + "sampler input is not a SCALAR accessor");
    if (input.values.empty()) fail(file, where + "sampler input has no keyframes");
    std::vector<double> times(input.values.begin(), input.values.end());
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i])) {
            fail(file, where + "keyframe time " + std::to_string(i) + " is not finite");
        }
        if (i > 0 && times[i] < times[i - 1]) {
            fail(file, where + "keyframe times decrease at keyframe " + std::to_string(i));
        }
    }
    return times;
}

GltfAnimationInfo info_of(const GltfDocument& doc, int index) {
    const tinygltf::Model& model = doc.model();
    const tinygltf::Animation& a = model.animations[index];
    const std::string where = "animation " + quoted_name(a, index) + ": ";
    GltfAnimationInfo info;
    info.index = index;
    info.name = a.name;
    for (std::size_t c = 0; c < a.channels.size(); ++c) {
        const tinygltf::AnimationChannel& ch = a.channels[c];
        const std::string at = where + "channel " + std::to_string(c) + ": ";
        GltfChannelInfo ci;
        ci.node = ch.target_node;
        ci.sampler = ch.sampler;
        if (ci.node >= static_cast<int>(model.nodes.size())) {
            fail(doc.path(), at + "target node " + std::to_string(ci.node) + " does not exist");
        }
        if (!parse_path(ch.target_path, ci.path)) {
            if (ci.node >= 0) fail(doc.path(), at + "unknown path '" + ch.target_path + "'");
            ci.node = -1;  // an extension's target (KHR_animation_pointer): ignored
        }
        if (ci.sampler < 0 || ci.sampler >= static_cast<int>(a.samplers.size())) {
            fail(doc.path(), at + "sampler " + std::to_string(ci.sampler) + " does not exist");
        }
        const tinygltf::AnimationSampler& s = a.samplers[ci.sampler];
        if (!parse_interpolation(s.interpolation, ci.interpolation)) {
            fail(doc.path(), at + "unknown interpolation '" + s.interpolation + "'");
        }
        const std::vector<double> times = read_times(model, s.input, doc.path(), at);
        info.duration_s = std::max(info.duration_s, times.back());
        info.channels.push_back(ci);
    }
    return info;
}

// Reads and checks the output of channel `c` against its input times.
GltfKeyframes read_keyframes(const GltfDocument& doc, int index, std::size_t c,
                             const GltfChannelInfo& ci) {
    const tinygltf::Model& model = doc.model();
    const tinygltf::Animation& a = model.animations[index];
    const tinygltf::AnimationSampler& s = a.samplers[ci.sampler];
    const std::string at = "animation " + quoted_name(a, index) + ": channel " + std::to_string(c) +
                           " (node " + std::to_string(ci.node) + " " + to_string(ci.path) + "): ";
    GltfKeyframes keys;
    keys.interpolation = ci.interpolation;
    keys.times = read_times(model, s.input, doc.path(), at);
    const AccessorFloats output = read_accessor_floats(model, s.output, doc.path());
    int expected_type = ci.path == GltfTargetPath::rotation ? 4 : 3;
    keys.components = expected_type;
    std::string unit;
    if (ci.path == GltfTargetPath::weights) {
        expected_type = 1;
        keys.components = morph_target_count(model, ci.node);
        if (keys.components < 0) fail(doc.path(), at + "the node has no mesh to morph");
        if (keys.components == 0) fail(doc.path(), at + "the node's mesh has no morph targets");
        unit = " (" + std::to_string(keys.components) + " morph targets per keyframe)";
    }
    if (output.components != expected_type) {
        fail(doc.path(), at + "sampler output has " + std::to_string(output.components) +
                             " components per element, expected " + std::to_string(expected_type));
    }
    const std::size_t per_key = static_cast<std::size_t>(keys.components) *
                                (keys.interpolation == GltfInterpolation::cubic_spline ? 3 : 1);
    const std::size_t expected = keys.times.size() * per_key;
    if (output.values.size() != expected) {
        fail(doc.path(), at + "sampler " + std::to_string(ci.sampler) + " has " +
                             std::to_string(keys.times.size()) + " input times but " +
                             std::to_string(output.values.size() / (expected_type)) +
                             " output values (expected " +
                             std::to_string(expected / expected_type) +
                             (keys.interpolation == GltfInterpolation::cubic_spline
                                  ? ": in-tangent, value and out-tangent per keyframe"
                                  : "") +
                             ")" + unit);
    }
    keys.values.assign(output.values.begin(), output.values.end());
    for (std::size_t i = 0; i < keys.values.size(); ++i) {
        if (!std::isfinite(keys.values[i])) {
            fail(doc.path(),
                 at + "output value " + std::to_string(i / keys.components) + " is not finite");
        }
    }
    // Slerp assumes unit quaternions, and files round them (AnimatedTriangle stores .707).
    // Cubic spline values stay as stored: their tangents are relative to them.
    if (ci.path == GltfTargetPath::rotation &&
        keys.interpolation != GltfInterpolation::cubic_spline) {
        normalise_quaternions(keys.values);
    }
    return keys;
}

}  // namespace

const char* to_string(GltfTargetPath path) {
    switch (path) {
        case GltfTargetPath::translation:
            return "translation";
        case GltfTargetPath::rotation:
            return "rotation";
        case GltfTargetPath::scale:
            return "scale";
        case GltfTargetPath::weights:
            return "weights";
    }
    return "?";
}

std::vector<GltfAnimationInfo> gltf_animations(const GltfDocument& doc) {
    std::vector<GltfAnimationInfo> out;
    for (std::size_t i = 0; i < doc.model().animations.size(); ++i) {
        out.push_back(info_of(doc, static_cast<int>(i)));
    }
    return out;
}

int find_gltf_animation(const GltfDocument& doc, const std::string& selector) {
    const std::vector<tinygltf::Animation>& all = doc.model().animations;
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (all[i].name == selector) return static_cast<int>(i);
    }
    if (!selector.empty() && std::all_of(selector.begin(), selector.end(),
                                         [](char c) { return c >= '0' && c <= '9'; })) {
        if (selector.size() < 10 && std::stoul(selector) < all.size()) return std::stoi(selector);
    }
    if (all.empty()) fail(doc.path(), "no animation '" + selector + "': the file has none");
    std::string names;
    for (std::size_t i = 0; i < all.size(); ++i) {
        names += (i == 0 ? "" : ", ") + quoted_name(all[i], static_cast<int>(i));
    }
    fail(doc.path(), "no animation '" + selector + "' (animations: " + names + ")");
}

glm::dmat4 GltfTrs::matrix() const {
    return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::dmat4(1.0), scale);
}

GltfAnimation GltfAnimation::prepare(const GltfDocument& doc, int index,
                                     std::vector<std::string>* warnings) {
    const tinygltf::Model& model = doc.model();
    if (index < 0 || index >= static_cast<int>(model.animations.size())) {
        fail(doc.path(), "animation " + std::to_string(index) + " does not exist (" +
                             std::to_string(model.animations.size()) + " animations)");
    }
    GltfAnimation anim;
    GltfAnimationInfo all = info_of(doc, index);
    anim.info_ = all;
    anim.info_.channels.clear();
    bool skipped = false;
    for (std::size_t c = 0; c < all.channels.size(); ++c) {
        const GltfChannelInfo& ci = all.channels[c];
        if (ci.node < 0) {
            skipped = true;
            continue;
        }
        anim.keyframes_.push_back(read_keyframes(doc, index, c, ci));
        anim.info_.channels.push_back(ci);
        int slot = -1;
        if (ci.path != GltfTargetPath::weights) {
            for (std::size_t i = 0; i < anim.nodes_.size(); ++i) {
                if (anim.nodes_[i].node == ci.node) slot = static_cast<int>(i);
            }
            if (slot < 0) {
                const tinygltf::Node& node = model.nodes[ci.node];
                if (!node.matrix.empty() && warnings != nullptr) {
                    warnings->push_back(doc.path() + ": node " + std::to_string(ci.node) +
                                        " is animated but has a matrix (glTF forbids this); its "
                                        "matrix is split into translation, rotation and scale");
                }
                anim.nodes_.push_back({ci.node, node_trs(node)});
                slot = static_cast<int>(anim.nodes_.size()) - 1;
            }
        }
        anim.channel_node_.push_back(slot);
    }
    if (skipped && warnings != nullptr) {
        warnings->push_back(doc.path() + ": animation " +
                            quoted_name(model.animations[index], index) +
                            ": channels without a target node are ignored");
    }
    return anim;
}

void GltfAnimation::apply(double time_s, GltfPose& pose) const {
    std::vector<GltfTrs> trs(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) trs[i] = nodes_[i].rest;
    std::vector<double> v;
    for (std::size_t c = 0; c < keyframes_.size(); ++c) {
        const GltfChannelInfo& ci = info_.channels[c];
        const bool rotation = ci.path == GltfTargetPath::rotation;
        sample_keyframes(keyframes_[c], time_s, rotation, v);
        REEL_CHECK(ci.node >= 0 && ci.node < static_cast<int>(pose.morph_weights.size()));
        switch (ci.path) {
            case GltfTargetPath::translation:
                trs[channel_node_[c]].translation = {v[0], v[1], v[2]};
                break;
            case GltfTargetPath::rotation:
                trs[channel_node_[c]].rotation = glm::dquat(v[3], v[0], v[1], v[2]);
                break;
            case GltfTargetPath::scale:
                trs[channel_node_[c]].scale = {v[0], v[1], v[2]};
                break;
            case GltfTargetPath::weights:
                pose.morph_weights[ci.node] = v;
                break;
        }
    }
    REEL_CHECK(pose.local_transforms.size() == pose.morph_weights.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        pose.local_transforms[nodes_[i].node] = trs[i].matrix();
    }
}

GltfPose gltf_pose_at(const GltfDocument& doc, const GltfAnimation* animation, double time_s) {
    GltfPose pose = gltf_rest_pose(doc);
    if (animation != nullptr) animation->apply(time_s, pose);
    return pose;
}

}  // namespace reel
