#pragma once
// The plots of `reel bench scale`, drawn from its scale.csv (renderer/bench/scale_bench.h):
// build time against triangle count (scale.png); the speed-vs-error report, frame time against
// SAH / sweep with each tree's image error against the reference tree's in the key
// (scale_frame_error.png); and the front of each candidate builder, build time against
// SAH / sweep (scale_front.png), with the recorded points of candidates that were tried and not
// kept (renderer/bench/results/candidates.csv, read with --candidates).

#include <string>
#include <vector>

namespace reel {

// One recorded point of a candidate builder that is not in the binary: a row of a candidates
// CSV, whose columns are candidates_csv_columns() in that order.
struct CandidatePoint {
    std::string candidate;  // its name (a branch, say)
    std::string scene;      // as scale.csv's mesh column names it: builtin:sphere-field
    long long triangles = 0;
    double build_ms = 0;        // median build time, as build_ms_median
    double sah_over_sweep = 0;  // its tree's SAH cost over the sweep oracle's
    std::string note;           // what it was and why it was not kept
};

const std::vector<std::string>& candidates_csv_columns();

// Throws Error naming the file and what is wrong: missing, a header other than
// candidates_csv_columns(), a ragged row, an empty name, or a number that does not parse or
// is not positive (a triangle count must be a whole number).
std::vector<CandidatePoint> read_candidates(const std::string& path);

// scale.png from DIR/scale.csv: build ms against triangles per builder, the procedural sweep
// as lines and the mesh files as points. False without gnuplot.
bool plot_scale(const std::string& dir);

// scale_frame_error.png from DIR/scale.csv: frame_ms (log) against sah_over_sweep, one series
// per builder and scene, each point labelled with its triangle count, the series' worst
// hit_mismatch and whitted_rmse_spp4 in its key. Rows without a SAH / sweep (the Embree scene
// anchors, points above the sweep limit) are left out. False without gnuplot or such rows.
bool plot_scale_frame_error(const std::string& dir);

// scale_front.png from DIR/scale.csv and `candidates`: build_ms_median (log) against
// sah_over_sweep, one series per builder and scene and one per candidate and scene, points
// labelled with their triangle counts. False without gnuplot or any point.
bool plot_scale_front(const std::string& dir, const std::vector<CandidatePoint>& candidates);

// All three plots from DIR, as `reel bench report` redraws them: the front with the candidates
// of DIR/candidates.csv, which a scale run with --candidates keeps there. False without
// gnuplot; throws Error for a bad candidates.csv.
bool plot_scale_all(const std::string& dir);

}  // namespace reel
