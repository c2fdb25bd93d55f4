#pragma once
// bvh.builder: auto. Each frame is built with the device builder that a cost model predicts
// makes the frame's build + trace the shortest: a frame of many triangles and few rays wants
// the fast build (lbvh), one of few triangles and many rays the better tree (gpu). The model's
// figures are this device's, learned from the frames already rendered, with the same timers
// that fill stats.csv; nothing here touches a device or a clock, so that given the same
// measurements it chooses the same builders.

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "renderer/batch/ray_estimate.h"

namespace reel {

// What a frame costs with one builder on this device.
struct BuilderCosts {
    // The build and the trace-time 8-wide layout (renderer/trace/wide_layout.h) of its tree,
    // per triangle: the layout is part of stats.csv's trace_ms, but its work grows with the
    // tree, not with the rays, so the model counts it with the build.
    double ns_per_triangle = 0;
    double ns_per_ray = 0;  // the trace kernels per ray counted (all kinds), layout excluded
};

// What the model knows of a frame before it is rendered.
struct FrameDemand {
    double triangles = 0;
    RayCounts rays;  // predicted (predicted_rays())
};

// build + trace of `demand` at `costs`, in ms.
double predicted_frame_ms(const BuilderCosts& costs, const FrameDemand& demand);

struct CandidateCosts {
    std::string builder;
    BuilderCosts costs;
};
// The candidate whose predicted_frame_ms() is least; a tie goes to the first listed.
// `candidates` must not be empty.
const std::string& cheapest_builder(const std::vector<CandidateCosts>& candidates,
                                    const FrameDemand& demand);

// What a rendered frame measured, from the numbers of its stats.csv row (FrameWork).
struct FrameMeasurement {
    std::string builder;  // the builder that built the frame's tree
    double triangles = 0;
    double build_ms = 0;   // stats.csv's build_ms
    double trace_ms = 0;   // stats.csv's trace_ms, layout included
    double layout_ms = 0;  // the part of trace_ms that was the layout
    RayCounts rays;        // as the tracer counted them
    RayCounts bound;       // ray_bound() of the frame
};

// The choice over a render's frames, in frame order: choose() before each frame, record()
// after it.
//  - Exploration: until each candidate has built `warmup_frames` + 1 frames, the next frame
//    goes to the candidate that has built the fewest (the first in the order given on a tie),
//    so with one warm-up frame two builders take turns: a, b, a, b. A builder's first frames in
//    a process are not learned from: its buffers are touched for the first time, and on PoCL
//    that made a 60 ms lbvh build at 1M triangles take 235-500 ms when it followed gpu's first
//    frame. A render's first frames are its warm-up frames anyway.
//  - Then each frame takes cheapest_builder() over each candidate's median costs of its last
//    `window` frames (the median shrugs off a frame that a shared machine slowed down).
//  - A candidate left unused for `remeasure_after` recorded frames builds the next frame once
//    more. Its one figure may be off: a builder's first frame pays for its buffers' first
//    touch, and a long animation drifts in size and ray count away from the frames that were
//    measured, while the model is linear in both. Spending one frame in `remeasure_after` on
//    the other builder bounds what a wrong figure can cost for the rest of the render, at
//    most 1/remeasure_after of the frame time the two builders differ by.
class BuilderChoice {
  public:
    struct Settings {
        int window = 5;            // frames per builder in the median
        int warmup_frames = 1;     // each builder's first frames, built but not learned from
        int remeasure_after = 32;  // recorded frames; 0: never re-measure
    };

    // `candidates`: device builder names, none twice, at least one.
    explicit BuilderChoice(std::vector<std::string> candidates);
    BuilderChoice(std::vector<std::string> candidates, Settings settings);

    // The builder for a frame of `triangles` whose rays are at most `bound` (ray_bound()).
    std::string choose(double triangles, const RayCounts& bound) const;
    // A frame rendered, with the builder it was built by; frames without triangles (nothing
    // was built) and builders that are not candidates teach nothing and are ignored.
    void record(const FrameMeasurement& m);

    // What the model would predict for the frame (the learned ray fractions applied).
    FrameDemand demand(double triangles, const RayCounts& bound) const;
    // The median costs of `builder`'s recorded frames; false before it has any.
    bool costs(const std::string& builder, BuilderCosts& out) const;
    // The median fractions of the ray bound that recorded frames used (1 before any).
    RayCounts ray_fractions() const;

    const std::vector<std::string>& candidates() const { return candidates_; }

  private:
    struct History {
        std::deque<BuilderCosts> recent;  // the last `window` frames, newest last
        int built = 0;                    // frames recorded, warm-up frames included
        long long last_frame = -1;        // the recorded frame it built last
    };

    std::vector<std::string> candidates_;
    Settings settings_;
    std::map<std::string, History> history_;
    std::deque<RayCounts> fractions_;  // the last `window` frames', newest last
    long long recorded_ = 0;           // frames recorded so far
};

}  // namespace reel
