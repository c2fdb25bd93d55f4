#pragma once
// `reel bench scale`: build time and SAH cost against triangle count, every builder side by
// side in one run (interleaved repetitions, so a noisy machine slows all builders alike).
// Writes scale.csv (with the gpu builder's modelled bytes moved), machine.csv and scale.png.

#include <string>
#include <vector>

namespace reel {

struct ScaleOptions {
    std::string mesh = "builtin:sphere-field";
    std::vector<int> sizes = {1000, 10000, 100000, 1000000, 4000000};
    std::vector<std::string> builders = {"gpu", "binned-cpu", "sweep", "embree"};
    int repeat = 3;
    int sweep_limit = 1100000;  // sweep is the quality oracle, not a contender: skip it above
    std::string device = "any";
    std::string out;  // folder for scale.csv; none when empty
};

void run_scale_bench(const ScaleOptions& options);

// scale.png from DIR/scale.csv: build ms against triangles per builder. False without gnuplot.
bool plot_scale(const std::string& dir);

}  // namespace reel
