#pragma once
// How many rays a frame asks of the Whitted tracer, before it is traced: what the per-frame
// builder choice (builder_choice.h) weighs a tree's cast speed by. The count follows what
// kernels/trace/whitted.cl and lights.h spawn and count (TraceStats' primary, shadow and
// secondary rays), so a prediction and the tracer's count of the same frame compare.

#include "renderer/util/render_settings.h"
#include "sequences/frame_scene.h"

namespace reel {

// Rays of a frame by the tracer's three kinds. Doubles: a bound with glass and a deep
// max_depth grows as 2^max_depth per sample and would overflow an integer.
struct RayCounts {
    double primary = 0, shadow = 0, secondary = 0;
    double total() const { return primary + shadow + secondary; }
};

// The most rays whitted.cl can spawn for `scene` (its lights included) rendered with
// `settings`:
//  - primary: width x height x the samples of sample_grid(spp), exactly;
//  - secondary: a hit at depth d < max_depth pushes a reflection when a material has
//    mirror > 0 or transmission > 0 and a refraction when one has transmission > 0, so a
//    sample's tree has at most 1 + b + ... + b^max_depth traced rays, b the children per hit
//    (2 with glass, 1 with mirrors only, 0 otherwise: then none, whatever max_depth says);
//  - shadow: each traced ray that hits casts one shadow ray per light (point, spot and
//    directional alike; emissive materials are not lights), at most.
RayCounts ray_bound(const FrameScene& scene, const RenderSettings& settings);

// How much of the bound a frame used, per kind (the tracer's count over ray_bound()): what
// hits and lit sides left of it. 1 for a kind whose bound is 0, so that it stays 0.
RayCounts bound_fractions(const RayCounts& counted, const RayCounts& bound);

// The rays predicted for a frame: its bound scaled, kind by kind, by the fractions of frames
// already traced (a neighbouring frame of an animation hits and lights about as much of its
// bound); before any frame was traced, fractions of 1 give the bound itself.
RayCounts predicted_rays(const RayCounts& bound, const RayCounts& fractions);

}  // namespace reel
