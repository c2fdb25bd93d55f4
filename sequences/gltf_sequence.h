#pragma once
// A glTF file as a Sequence: the chosen animation evaluated at each frame time (holding the
// first and last keyframes outside its range). Like the static mesh sequences, a scene that
// brings no lights gets default_light() and one without a perspective camera gets a
// framing_camera() of its first frame, so every glTF renders as it comes.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sequences/gltf_scene.h"
#include "sequences/sequence.h"

namespace reel {

class GltfSequence : public Sequence {
  public:
    explicit GltfSequence(GltfScene scene);

    FrameScene evaluate(double time_s) const override;
    // Built on the first call (make_gltf_rig copies every rest vertex), so that `reel info`,
    // `reel bench` and the host paths, which never ask, do not pay for it. The frame loop asks
    // from one thread only, but this is a const accessor of a possibly shared sequence, so the
    // build is guarded by std::call_once; an exception from the build propagates to the caller
    // and the next call tries again.
    const Rig* rig() const override;
    FrameScene evaluate_posed(double time_s, RigPose& pose) const override;
    double duration_s() const override { return scene_.duration_s(); }
    // "Box.glb (glTF, animation 0 'Wheels', 1.25 s, 3624 triangles)"; a file with several
    // scenes also names the one shown ("scene 1 'Night', ").
    std::string description() const override;

    const GltfScene& scene() const { return scene_; }

  private:
    GltfScene scene_;
    mutable std::once_flag rig_once_;
    mutable std::optional<Rig> rig_;         // set by rig()
    std::optional<Camera> fallback_camera_;  // when the file has no perspective camera
};

// Opens a .gltf or .glb file as a sequence. Errors are reel::Error naming the file; warnings
// are appended to `warnings` when not null.
std::unique_ptr<Sequence> open_gltf_sequence(const std::string& path,
                                             const GltfSceneOptions& options = {},
                                             std::vector<std::string>* warnings = nullptr);

}  // namespace reel
