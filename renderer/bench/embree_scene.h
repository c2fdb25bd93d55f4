#pragma once
// Embree's own BVH build, as an Embree user gets it: the triangles as one triangle geometry
// of an RTCScene, built by rtcCommitScene. It is the speed anchor of `reel bench scale`
// ("embree-scene", the scene's default quality, every hardware thread: two here, as PoCL
// uses), and the scene the trace anchor casts rays into (renderer/bench/embree_anchor.h).
// Embree builds its own 4-wide tree, which reel cannot read, so an EmbreeScene has a time and
// no tree; `embree` and `embree-medium` (bvh/embree_builder.h, rtcBuildBVH) are the Embree
// builds whose trees reel validates. Available when reel is built with Embree.

#include <memory>
#include <span>

#include "kernels/shared/primitive.h"

// As embree3/rtcore_scene.h declares it, so that this header need not include Embree.
typedef struct RTCSceneTy* RTCScene;

namespace reel {

// The name of the anchor among `reel bench scale`'s builders.
inline constexpr const char* kEmbreeSceneAnchor = "embree-scene";

bool embree_scene_available();

class EmbreeScene {
  public:
    enum class Quality { scene_default, high };  // RTC_BUILD_QUALITY_MEDIUM, _HIGH

    // An Embree device with `threads` threads (0: Embree's default, every hardware thread).
    // Throws Error when Embree is not built in or fails.
    explicit EmbreeScene(int threads = 0);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Builds a scene over `triangles`, replacing the last one, and returns rtcCommitScene's
    // wall time in ms (the geometry buffers are filled before the clock starts).
    double build(std::span<const Triangle> triangles, Quality quality);

    RTCScene scene() const;  // the last build's scene, owned by this object

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace reel
