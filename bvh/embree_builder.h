#pragma once
// Embree's rtcBuildBVH as a baseline for build speed and tree quality (only built with
// REEL_WITH_EMBREE). Embree builds into temporary nodes with our leaf sizes, depth cap and
// K_T / K_I; the result is converted to reel's 32-byte layout with boxes recomputed from
// triangle_bounds(), so it passes validate() like every other builder.

#include <memory>
#include <span>

#include "bvh/build_settings.h"
#include "bvh/builder.h"

namespace reel {

class EmbreeBuilder : public Builder {
  public:
    // RTC_BUILD_QUALITY_HIGH ("embree") or RTC_BUILD_QUALITY_MEDIUM ("embree-medium"). Without
    // spatial splits (which would reference a triangle from several leaves) Embree 3 builds
    // both with the same binned SAH, so the two give the same trees; both names are kept for
    // the benchmark's columns. RTC_BUILD_QUALITY_LOW ("embree-low") is Embree's Morton-code
    // builder: the tree quality an Embree user trades for build speed, beside reel's lbvh.
    enum class Quality { high, medium, low };

    // Creates the builder's RTCDevice. Throws Error if settings.validate() does or Embree
    // cannot create a device.
    explicit EmbreeBuilder(const BuildSettings& settings, Quality quality = Quality::high);
    ~EmbreeBuilder() override;
    EmbreeBuilder(const EmbreeBuilder&) = delete;
    EmbreeBuilder& operator=(const EmbreeBuilder&) = delete;

    const char* name() const override;
    // Throws Error on non-finite input, or if Embree fails, e.g. "depth limit reached" when
    // max_depth levels cannot hold every triangle in leaves of max_leaf_size.
    Bvh build(std::span<const Triangle> triangles) override;

  private:
    struct Device;  // owns the RTCDevice; keeps embree3/rtcore.h out of this header

    BuildSettings settings_;
    Quality quality_;
    std::unique_ptr<Device> device_;
};

}  // namespace reel
