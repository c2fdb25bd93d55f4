#pragma once
// The `reel bench scale` section of report.md: every row of scale.csv with its floors, the
// builders side by side per mesh (ms, Mtris/s, ratios to Embree and to the sweep oracle), and
// the paper's build times next to reel's at comparable sizes.

#include <string>
#include <vector>

namespace reel {

// Sopin, Bogolepov, Ulyanov (GraphiCon 2011), build times on a GTX 480 as issue #8 quotes them.
struct PaperFigure {
    long long triangles;
    double build_ms;
};
const std::vector<PaperFigure>& paper_figures();

// The section from DIR/scale.csv; `gb_per_s` and `launch_us` are machine.csv's measured
// limits (the floors of the gpu rows), `machine_device` its OpenCL device.
std::string scale_report_section(const std::string& dir, double gb_per_s, double launch_us,
                                 const std::string& machine_device);

}  // namespace reel
