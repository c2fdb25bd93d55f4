#pragma once
// What a device build would take on a named GPU, predicted from what a build here counts: the
// bytes each level moves (bytes_model.h), the kernels it launches, the planning of each level
// and the host's wait for each level's counters. No GPU has been lent to the project yet
// (tests/gpu/bench-on-device.sh is ready to check the prediction when one is); until then this
// says where the time would go, and so which part must shrink first.
//
// The model, per level of the measured build (its split decisions are the same on any device;
// work-groups, and the partial-bin bytes they move, are recounted for the GPU launch shape,
// GpuLaunchShape::for_device):
// - memory: the level's bytes at `bandwidth_efficiency` x the published bandwidth, scaled by
//   the share of the SMs its work-groups fill (one resident group per SM is taken to draw
//   1/SMs of the bandwidth; fewer groups leave SMs idle);
// - launches: `launch_us` per kernel (dependent kernels on one in-order queue; assumed, not
//   published);
// - planning: the level's tasks in groups of plan_tasks_per_group, each work-item of a group
//   waiting one global-memory latency (`memory_latency_us`, assumed) per pass over its share
//   (5 passes in emit_level, 8 over emit_count, emit_write and plan_write) and per group-map
//   entry it fills;
// - launches and sync: a level is queued while the one above runs, for the bounds that level's
//   counts give (GpuLaunchShape::overlap_levels, bvh/level_grid.h), so it may launch stages
//   that turn out empty; the host's read of each level's counts is taken to be hidden behind
//   the level, leaving the root's read and the wait at the end (`sync_us` each, assumed);
// - subtrees: every small node of the build is one work-item of one launch after the last
//   level, and a warp waits for its slowest lane, so the launch lasts at least one subtree of
//   the largest small size (small_threshold - 1 triangles): size x log2(size / 4) binning
//   steps at `subtree_op_ns` each (assumed: ~40 cycles a triangle and level, its data from
//   L1/L2, not registers); its bytes move at the fill of all the build's subtree groups;
// plus the bounds and finalize passes at the full efficient bandwidth and their launches.
// Terms add: nothing overlaps, as each launch waits for the one before.

#include <span>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "bvh/builder.h"
#include "bvh/gpu_launch_shape.h"
#include "renderer/bench/bytes_model.h"

namespace reel {

struct GpuSpec {
    std::string name;           // as given to --gpu-model
    std::string title;          // "NVIDIA H100 SXM5 80 GB"
    double bandwidth_gb_s = 0;  // published peak DRAM bandwidth
    int sms = 0;                // published streaming multiprocessors (compute units)
    // Assumptions, the same for every GPU listed (see above).
    double bandwidth_efficiency = 0.7;
    double launch_us = 4.0;
    double sync_us = 10.0;
    double memory_latency_us = 0.5;
    double subtree_op_ns = 20.0;
};

// The GPUs the model knows, by --gpu-model name.
const std::vector<GpuSpec>& known_gpus();
// Throws Error naming the known ones when `name` is not among them.
const GpuSpec& gpu_spec(const std::string& name);

struct GpuBuildPrediction {
    std::string builder = kDeviceBuilder;  // whose build: "gpu" here, "lbvh" (lbvh_time_model.h)
    double memory_ms = 0;
    double launch_ms = 0;
    double planning_ms = 0;
    double sync_ms = 0;
    double subtree_ms = 0;
    int launches = 0;
    int levels = 0;
    double bytes = 0;  // modelled, with the GPU's work-groups
    double total_ms() const { return memory_ms + launch_ms + planning_ms + sync_ms + subtree_ms; }
};

// `levels` as the build measured here counted them (level_work()); `triangles` and `nodes` of
// that build. The levels' work-groups are recounted for the GPU launch shape
// (gpu_level_work()) and their bytes modelled with those.
GpuBuildPrediction predict_gpu_build(const GpuSpec& gpu, std::span<const LevelWork> levels,
                                     long long triangles, long long nodes,
                                     const BuildSettings& settings);

// The launch shape the paper's builder picks on any GPU (GpuLaunchShape::for_device), for the
// default settings' bins: the shape both models predict for.
GpuLaunchShape modelled_gpu_shape();

// `levels` with the large, medium and reduction work-groups the GPU launch shape would run.
std::vector<LevelWork> gpu_level_work(std::span<const LevelWork> levels);

// The project's goal for one device build at 1M triangles (issue 16): under 2 ms.
constexpr double kGpuBuildGoalMs = 2.0;

// gpu_model.csv, which `reel bench build --gpu-model` (a row per frame) and `reel bench scale
// --gpu-model` (a row per size and modelled builder, frame 0) write and `reel bench report`
// reads. The last column, `builder`, names the builder predicted (the prediction's); files
// written before it existed hold the gpu builder's rows only.
const std::vector<std::string>& gpu_model_csv_columns();
std::vector<std::string> gpu_model_csv_row(const std::string& scene, int frame, long long triangles,
                                           const GpuSpec& gpu, const GpuBuildPrediction& p,
                                           double measured_ms, const std::string& measured_device);

// The assumptions above, with `gpu`'s numbers, as Markdown bullets for the report.
std::string gpu_model_assumptions(const GpuSpec& gpu);

}  // namespace reel
