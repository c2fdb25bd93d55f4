#pragma once
// Embree's per-frame rebuild as an Embree user who rebuilds every frame gets it: one RTCScene
// (RTC_SCENE_FLAG_DYNAMIC, RTC_BUILD_QUALITY_LOW: Embree's Morton builder) with one triangle
// geometry (also LOW) over vertex and index buffers this object owns and shares with Embree
// (rtcSetSharedGeometryBuffer), all created once and kept across frames. Each frame rewrites
// the vertex buffer, then rtcUpdateGeometryBuffer, rtcCommitGeometry and rtcCommitScene.
// It is the `embree-scene-low` anchor of `reel bench scale` (issue #28: the build a frame of
// reel's has to beat); like embree-scene (embree_scene.h) it has a time and a tree Embree
// casts into, none that reel can read. Available when reel is built with Embree.

#include <memory>
#include <span>

#include "kernels/shared/primitive.h"

// As embree3/rtcore_scene.h declares it, so that this header need not include Embree.
typedef struct RTCSceneTy* RTCScene;

namespace reel {

// The name of the anchor among `reel bench scale`'s builders.
inline constexpr const char* kEmbreeSceneLowAnchor = "embree-scene-low";

class EmbreeDynamicScene {
  public:
    // An Embree device with `threads` threads (0: Embree's default, every hardware thread),
    // and the kept scene and geometry, still without buffers. Throws Error when Embree is not
    // built in or fails.
    explicit EmbreeDynamicScene(int threads = 0);
    ~EmbreeDynamicScene();
    EmbreeDynamicScene(const EmbreeDynamicScene&) = delete;
    EmbreeDynamicScene& operator=(const EmbreeDynamicScene&) = delete;

    // One frame: writes `triangles` into the kept vertex buffer, then updates and commits.
    // Returns the wall ms of what the user waits for once the frame is posed: the buffer
    // update, rtcCommitGeometry and rtcCommitScene. The vertex rewrite is left out, as reel's
    // build times leave out posing the frame and uploading it (bvh/builder.h's total_ms).
    // A triangle count other than the last frame's re-creates the buffers (shared anew; the
    // sharing is inside the time, the allocation and the writes are not).
    double build(std::span<const Triangle> triangles);

    RTCScene scene() const;  // the committed scene of the last frame, owned by this object

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace reel
