// `reel compare A B`: two EXR files or two output folders (frames matched by number), a row of
// measures per frame, and exit code 0 (within the thresholds) or 1 (different, or a frame on
// one side only) for scripts and CI (renderer/compare/comparison.h).

#include <cstdio>
#include <memory>
#include <string>

#include "renderer/cli/commands.h"
#include "renderer/cli/threshold_options.h"
#include "renderer/compare/comparison.h"

namespace reel {
namespace {

struct CompareCommandOptions {
    std::string a, b;
    bool json = false;
    CompareOptions compare;
    ThresholdOverrides thresholds;
};

// The thresholds of the command line over idiff's defaults. The default "no pixel over 1e-6"
// bar stands only while no other limit is given: `--max-rmse 0.01` alone asks for that limit,
// not for it on top of exact equality.
CompareThresholds command_thresholds(const ThresholdOverrides& o) {
    CompareThresholds t;
    const bool other_limit = o.max_abs || o.max_rmse || o.min_psnr || o.max_perceptual_fraction;
    if (other_limit && !o.pixel_threshold && !o.max_pixel_fraction) t.max_pixel_fraction.reset();
    return with_overrides(t, o);
}

int run_compare(CompareCommandOptions& o) {
    o.compare.thresholds = command_thresholds(o.thresholds);
    const Comparison c = compare_renders(o.a, o.b, o.compare);
    if (o.json)
        std::printf("%s\n", comparison_json(c).dump(2).c_str());
    else
        std::printf("%s", comparison_table(c).c_str());
    return c.passed() ? 0 : 1;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<CompareCommandOptions>();
    auto* cmd = app.add_subcommand(
        "compare",
        "Compare two EXR files, or two output folders frame by frame: RMSE, largest difference, "
        "PSNR, pixels over the threshold, NaN/Inf counts");
    cmd->footer(
        "Folders are matched by frame number (the digits before .exr); a frame on one side only "
        "fails. Without threshold flags any pixel off by more than 1e-6 fails, as with idiff; "
        "a limit flag alone (--max-rmse, --max-abs, ...) replaces that default. "
        "Exit code 0: within the thresholds; 1: different, or an error (one `error:` line).");
    cmd->add_option("a", o->a, "an EXR file or an output folder")->required();
    cmd->add_option("b", o->b, "the same kind: an EXR file or an output folder")->required();
    cmd->add_flag("--json", o->json, "print the measures as JSON instead of a table");
    cmd->add_option("--diff", o->compare.diff_dir,
                    "write a false-colour difference PNG per compared frame into this folder "
                    "(<A's frame name>.diff.png)");
    cmd->add_option("--diff-scale", o->compare.diff_scale,
                    "the difference shown at the top of the colour map (default: each frame's "
                    "largest difference)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--pattern", o->compare.pattern,
                    "folders: compare only frames named by this output.pattern, e.g. "
                    "frame_%04d.exr (default: any *NNNN.exr)");
    add_threshold_options(cmd, o->thresholds);
    cmd->callback([o, &exit_code] { exit_code = run_compare(*o); });
}

}  // namespace reel
