// `reel stats merge OUTDIR`: combine the per-shard statistics files of a sharded render into one
// stats.csv (renderer/batch/stats_merge.h). `reel stats plot OUTDIR`: draw a stats.csv as a PNG
// (renderer/preview/stats_plot.h).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "renderer/batch/stats_merge.h"
#include "renderer/cli/commands.h"
#include "renderer/job/job.h"
#include "renderer/preview/stats_plot.h"

namespace reel {
namespace {

struct MergeOptions {
    std::string dir;
    std::string stats = "stats.csv";
    std::string frames;
    bool overwrite = false;
};

void run_merge(const MergeOptions& o) {
    StatsMergeOptions options;
    options.stats = o.stats;
    options.overwrite = o.overwrite;
    if (!o.frames.empty()) {
        Job range;
        range.frames = parse_frame_range(o.frames);
        options.expected_frames = job_frame_list(range, 0.0);
    }
    const StatsMergeResult result = merge_shard_stats(o.dir, options);
    std::printf("merged %zu shard files (%d frames) into %s\n", result.shard_files.size(),
                result.rows, result.path.c_str());
}

struct PlotOptions {
    std::string dir;
    std::string stats = "stats.csv";
    std::string out;  // default: OUTDIR/<stats name>.png
};

void run_plot(const PlotOptions& o) {
    namespace fs = std::filesystem;
    const std::string csv = (fs::path(o.dir) / o.stats).string();
    const std::string png =
        o.out.empty() ? (fs::path(o.dir) / fs::path(o.stats).replace_extension(".png")).string()
                      : o.out;
    const int frames = plot_stats(csv, png);
    std::printf("wrote %s: %d frames of %s\n", png.c_str(), frames, csv.c_str());
}

}  // namespace

void add_stats_command(CLI::App& app, int& exit_code) {
    auto* stats = app.add_subcommand("stats", "Work with the statistics CSV files of renders");
    stats->require_subcommand(1);
    auto o = std::make_shared<MergeOptions>();
    auto* merge = stats->add_subcommand(
        "merge",
        "Combine the shard files OUTDIR/stats.shard-I-of-N.csv of `reel render --shard I/N` into "
        "OUTDIR/stats.csv sorted by frame; fails, naming frames and files, on a missing shard "
        "file, a missing frame or a frame in two files");
    merge->add_option("outdir", o->dir, "the job's output.dir")->required();
    merge->add_option("--stats", o->stats,
                      "the job's output.stats, the merged file's name (default stats.csv)");
    merge->add_option("--frames", o->frames,
                      "A-B[:step]: the frames that must be present (default: from the smallest "
                      "to the largest present frame, which finds holes but not missing ends)");
    merge->add_flag("--overwrite", o->overwrite, "replace an existing merged file");
    merge->callback([o, &exit_code] {
        run_merge(*o);
        exit_code = 0;
    });

    auto p = std::make_shared<PlotOptions>();
    auto* plot = stats->add_subcommand(
        "plot",
        "Draw OUTDIR/stats.csv as a PNG (gnuplot): build time per stage and in all, and trace "
        "time, per frame in ms on a log scale, with the triangles on the right-hand axis");
    plot->add_option("outdir", p->dir, "the job's output.dir")->required();
    plot->add_option("--stats", p->stats,
                     "the job's output.stats, the CSV's name in OUTDIR (default stats.csv)");
    plot->add_option("-o,--out", p->out, "the PNG (default: OUTDIR/stats.png, after --stats)");
    plot->callback([p, &exit_code] {
        run_plot(*p);
        exit_code = 0;
    });
}

}  // namespace reel
