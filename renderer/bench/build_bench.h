#pragma once
// `reel bench build SCENE`: per frame of an animation, the device build's time per stage and
// per kernel kind (OpenCL profiling events), its host overhead, launches, levels, the bytes
// the build moves (bytes_model.h) and the tree's SAH cost; with the floors of
// device_limits.h beside them. Writes build.csv, build_levels.csv, machine.csv, build.png, and
// with a GPU model gpu_model.csv (the prediction of gpu_time_model.h per frame).

#include <string>

#include "bvh/build_settings.h"
#include "renderer/bench/device_limits.h"
#include "renderer/plot/csv_table.h"

namespace reel {

struct BuildBenchOptions {
    std::string scene;
    std::string frames;  // "A-B" or "A" (inclusive); "" = every frame of the scene
    double fps = 24;
    int repeat = 3;  // timed builds per frame after a warm-up; the median one is reported
    std::string device = "any";
    std::string platform;  // device.platform; empty: reel's order
    std::string out = "out/bench";
    BuildSettings settings;
    // Also predict each frame's build on this GPU (gpu_time_model.h: known_gpus()) and write
    // gpu_model.csv; "" none.
    std::string gpu_model;
};

// The columns of build.csv and build_levels.csv (the tests pin them).
const std::vector<std::string>& build_csv_columns();
const std::vector<std::string>& build_levels_csv_columns();

// The floors of one build: bytes over bandwidth, launches times launch latency.
struct BuildFloors {
    double bytes_ms = 0, launch_ms = 0;
    double total_ms() const { return bytes_ms + launch_ms; }
};
BuildFloors build_floors(double bytes, int launches, const DeviceLimits& limits);

void run_build_bench(const BuildBenchOptions& options);

// Draws build.png from DIR/build.csv (per-stage and total ms per frame, with the floor).
// Returns false when gnuplot is not installed.
bool plot_build(const std::string& dir);

}  // namespace reel
