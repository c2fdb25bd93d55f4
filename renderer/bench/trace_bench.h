#pragma once
// `reel bench trace`: trace throughput in Mrays/s for primary, shadow and secondary rays
// separately, the same frame traced through each builder's BVH, and Embree's rtcIntersect1 on
// the same primary rays as the CPU anchor. Writes trace.csv, trace_builders.csv, machine.csv,
// trace.png.
//
// The trace kernel shoots all ray kinds in one launch, so the kinds are separated by three
// timed configurations of the same frame and BVH (repetitions interleaved):
//   P = no lights, max_depth 0      -> primary rays only:   primary Mrays/s = primary / t_P
//   S = the lights, max_depth 0     -> primary + shadow:    shadow  Mrays/s = shadow_S / (t_S -
//   t_P) F = the lights, full max_depth  -> everything:          secondary Mrays/s = secondary_F /
//       (t_F - t_S - (shadow_F - shadow_S) / shadow rate)   (secondary hits cast shadow rays too)
// Shading is inside each difference, so these are rays shaded per second, not bare traversal.
// A difference that the machine's noise makes <= 0 is reported as nan.
//
// The Embree anchor (embree_anchor.h) runs one pass per repetition right after reel's primary
// run on the gpu tree; reel_over_anchor is the median over repetitions of (primary rate /
// anchor rate) of those neighbouring runs, so a change of the shared machine's load between
// repetitions cancels instead of landing on one side (anchor_mrays is from the median anchor
// pass, so primary_mrays / anchor_mrays can differ from it when the load moved).
//
// Traversal reads the 8-wide layout that the tracer derives from each BVH on the device
// (renderer/trace/wide_layout.h); its conversion time is part of every trace_ms (so of the primary
// rate and of reel_over_anchor) and reported alone as layout_ms; reel_over_anchor_no_layout
// leaves it out, as Embree's own per-scene build (rtcCommitScene) is left out of its time.
//
// The primary cast (renderer/bench/primary_cast.h) is the like-for-like comparison with
// rtcIntersect1: the same rays through the same traversal, closest hit only. It runs between
// reel's primary run and the anchor pass of each repetition: cast_mrays, cast_over_anchor
// (and _no_layout) as above, and cast_agreement, the share of rays whose triangle (or miss)
// is Embree's, from one untimed pass of each.

#include <string>
#include <vector>

#include "renderer/bench/scale_bench.h"
#include "renderer/plot/csv_table.h"

namespace reel {

struct TraceBenchOptions {
    std::vector<std::string> scenes = {"builtin:sphere-field:n=100000",
                                       "builtin:sphere-field:n=1000000", "builtin:demo"};
    std::vector<std::string> builders = default_bench_builders();
    int width = 640, height = 360, spp = 1, max_depth = 6;
    int repeat = 3;
    int anchor_threads = 2;
    std::string device = "any";
    std::string platform;  // device.platform; empty: reel's order
    std::string out = "out/bench";
};

const std::vector<std::string>& trace_csv_columns();
const std::vector<std::string>& trace_builders_csv_columns();

// The derivation above; times in ms. nan where a difference is not positive or a count is 0.
struct RayRates {
    double primary = 0, shadow = 0, secondary = 0;  // Mrays/s
};
RayRates derive_ray_rates(double t_primary, double t_shadow, double t_full, long long primary_rays,
                          long long shadow_rays_s, long long shadow_rays_f,
                          long long secondary_rays_f);

void run_trace_bench(const TraceBenchOptions& options);

// trace.png: Mrays/s per ray kind and scene, reel beside Embree. False without gnuplot.
bool plot_trace(const std::string& dir);

}  // namespace reel
