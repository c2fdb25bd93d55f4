#pragma once
// The builder interface: triangles in, Bvh out. All builders take the same BuildSettings.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "bvh/bvh.h"
#include "kernels/shared/primitive.h"

namespace reel {

class ClContext;

// Per-build timings. Device builders fill the stage fields from OpenCL profiling events;
// host builders fill only total_ms. All in milliseconds.
struct BuildTimings {
    double total_ms = 0;  // host wall time of build(), uploads and downloads excluded
    double device_ms = 0;  // sum of the build's kernel times (0 for host builders)
    double large_ms = 0, medium_ms = 0, small_ms = 0;  // per stage (bin+split+partition)
    double bin_ms = 0, split_ms = 0, partition_ms = 0;  // per kernel kind, all stages
    double other_ms = 0;   // bounds, planning, node emission, leaf output
    int launches = 0;      // kernel launches in the build
    int levels = 0;        // task-queue levels processed
};

class Builder {
  public:
    virtual ~Builder() = default;
    virtual const char* name() const = 0;
    // Builds over `triangles`; throws Error on non-finite input.
    virtual Bvh build(std::span<const Triangle> triangles) = 0;
    // Timings of the last build().
    const BuildTimings& last_timings() const { return timings_; }

  protected:
    BuildTimings timings_;
};

// "gpu" (needs `cl`), "binned-cpu", "sweep", "embree" (when built with Embree).
// Throws Error for an unknown name, listing the known ones.
std::unique_ptr<Builder> make_builder(const std::string& name, const BuildSettings& settings,
                                      ClContext* cl = nullptr);
std::vector<std::string> builder_names();

// Rejects NaN/Inf vertices before any build: Error naming the first bad triangle.
void require_finite(std::span<const Triangle> triangles);

}  // namespace reel
