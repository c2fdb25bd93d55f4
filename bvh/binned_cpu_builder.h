#pragma once
// The device builder's algorithm on the host, single-threaded and plain: the same bins,
// the same choose_split() (kernels/shared/sah.h), the same level-order node numbering and
// sorted leaves. Where the device divides with correct rounding, both produce the same
// bytes, which is how the tests check the device builder.

#include "bvh/builder.h"

namespace reel {

class BinnedCpuBuilder : public Builder {
  public:
    explicit BinnedCpuBuilder(const BuildSettings& settings);
    const char* name() const override { return "binned-cpu"; }
    Bvh build(std::span<const Triangle> triangles) override;

  private:
    BuildSettings settings_;
};

}  // namespace reel
