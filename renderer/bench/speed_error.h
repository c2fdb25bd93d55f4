#pragma once
// `reel bench error`: what each speed setting costs in accuracy.
// - BVH: bins 4/8/16/32/64 (top_bins set equal, so the setting applies at every node) x leaf
//   sizes 1..8 on the gpu builder -> build ms, SAH cost excess over the sweep oracle with the
//   same leaf size, trace ms of the frame through that tree. Pareto front over all three.
//   Beside the times, counted work that does not move between runs: the build's bytes (the
//   bytes model) and, from the counting trace variant, wide-node visits and triangle tests
//   per ray (weighed K_T and K_I into trace work per ray); pareto_counted is the front over
//   (build bytes, trace work per ray).
// - Image: device (float) renders at spp 1/4/16/64 and the double-precision reference at spp
//   1/4/16 -> frame ms vs RMSE, PSNR and max error (OIIO compare) against the double reference
//   at spp 64. Pareto front over (frame ms, RMSE), RMSE at 3 significant digits.
// Writes speed_error_bvh.csv, speed_error_image.csv, machine.csv and two PNG plots.

#include <string>
#include <vector>

namespace reel {

struct SpeedErrorOptions {
    std::string bvh_scene = "builtin:sphere-field:n=100000";
    std::vector<int> bins = {4, 8, 16, 32, 64};
    std::vector<int> leaf_sizes = {1, 2, 3, 4, 5, 6, 7, 8};
    int bvh_width = 640, bvh_height = 360;
    std::string image_scene = "builtin:demo";
    double image_time_s = 0.0;
    std::vector<int> spp = {1, 4, 16, 64};
    int image_width = 160, image_height = 90;
    int reference_spp = 64;
    int repeat = 3;
    std::string device = "any";
    std::string platform;  // device.platform; empty: reel's order
    std::string out = "out/bench";
};

const std::vector<std::string>& speed_error_bvh_columns();
const std::vector<std::string>& speed_error_image_columns();

void run_speed_error_bench(const SpeedErrorOptions& options);

// speed_error_bvh.png (SAH excess and trace ms against build ms) and speed_error_image.png
// (RMSE against frame ms), Pareto points marked. False without gnuplot.
bool plot_speed_error(const std::string& dir);

}  // namespace reel
