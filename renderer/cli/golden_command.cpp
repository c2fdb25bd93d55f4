// `reel golden record JOB.yaml DIR` and `reel golden check JOB.yaml DIR`: golden-image tests of
// a user's own clip (renderer/golden/golden.h). check's exit code is 0 when every frame is
// within the recorded thresholds and 1 when one drifts, so CI can run it.

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "renderer/batch/interrupt.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/threshold_options.h"
#include "renderer/golden/golden.h"

namespace reel {
namespace {

void add_render_options(CLI::App* cmd, std::string& frames, std::vector<std::string>& sets) {
    cmd->add_option("--frames", frames,
                    "frames A-B[:step] (inclusive; replaces the job's frames: range)");
    cmd->add_option("--set", sets,
                    "override a job key, e.g. --set image.width=320 (repeatable), as in "
                    "`reel render`")
        ->allow_extra_args(false);
}

void run_record(GoldenRecordOptions& o) {
    o.tty = ::isatty(::fileno(stdout)) == 1;
    o.stop = &install_interrupt_handlers();
    const GoldenRecordResult r = record_goldens(o);
    std::printf("recorded %zu golden frames (%d-%d:%d) on %s in %s\n", r.manifest.frame_list.size(),
                r.manifest.frames.start, r.manifest.frames.end.value_or(r.manifest.frames.start),
                r.manifest.frames.step, r.manifest.device.c_str(), r.manifest_path.c_str());
}

int run_check(GoldenCheckOptions& o, bool json) {
    // With --json, stdout carries the JSON alone; the render's progress goes to stderr.
    if (json) o.log = stderr;
    o.tty = ::isatty(::fileno(o.log)) == 1;
    o.stop = &install_interrupt_handlers();
    const GoldenCheckResult r = check_goldens(o);
    const Comparison& c = r.comparison;
    if (json) {
        nlohmann::json out = comparison_json(c);
        out["notes"] = r.notes;
        out["render_dir"] = r.render_kept ? nlohmann::json(r.render_dir) : nlohmann::json(nullptr);
        std::printf("%s\n", out.dump(2).c_str());
        return c.passed() ? 0 : 1;
    }
    for (const std::string& note : r.notes) std::printf("note: %s\n", note.c_str());
    std::printf("%s", comparison_table(c).c_str());
    if (c.passed()) {
        std::printf("golden check passed: %zu frames of %s within its thresholds\n",
                    c.frames.size(), c.b.c_str());
    } else {
        // check_goldens() refuses unrecorded frames before rendering, so every frame is
        // compared and what fails is a drift.
        const std::string why = "frames that drift: " + frame_list_text(c.failing_frames());
        std::printf("golden check FAILED: %s\n", why.c_str());
    }
    if (r.render_kept)
        std::printf("the check's render and its difference images are in %s\n",
                    r.render_dir.c_str());
    return c.passed() ? 0 : 1;
}

}  // namespace

void add_golden_command(CLI::App& app, int& exit_code) {
    auto* golden = app.add_subcommand(
        "golden",
        "Golden-image tests of your own clip: record its frames once, check later renders");
    golden->require_subcommand(1);

    auto rec = std::make_shared<GoldenRecordOptions>();
    auto* record = golden->add_subcommand(
        "record",
        "Render the job's frames into DIR with a manifest (golden.yaml: job hash, reel version, "
        "device, builder, frames and the thresholds a check uses)");
    record->add_option("job", rec->job, "YAML job file")->required();
    record->add_option("dir", rec->dir, "the folder for the golden frames")->required();
    add_render_options(record, rec->frames, rec->sets);
    record->add_flag("--overwrite", rec->overwrite, "replace goldens recorded earlier in DIR");
    record->add_flag("--quiet", rec->quiet, "no progress lines");
    add_threshold_options(record, rec->thresholds);
    record->footer(
        "Threshold flags set what the manifest holds later renders to; by default at most 0.1% "
        "of the pixels may be off by more than 0.01 and none by more than 0.1, and no NaN/Inf.");
    record->callback([rec, &exit_code] {
        run_record(*rec);
        exit_code = 0;
    });

    auto chk = std::make_shared<GoldenCheckOptions>();
    auto json = std::make_shared<bool>(false);
    auto* check = golden->add_subcommand(
        "check",
        "Render the job again into a scratch folder and compare every frame with the goldens in "
        "DIR under the manifest's thresholds; exit code 1 names the frames that drift");
    check->add_option("job", chk->job, "YAML job file")->required();
    check->add_option("dir", chk->dir, "the folder of `reel golden record`")->required();
    add_render_options(check, chk->frames, chk->sets);
    check->add_option("--out", chk->out,
                      "render into this (empty or new) folder and keep it (default: a scratch "
                      "folder, removed when the check passes)");
    check->add_option("--diff", chk->diff_dir,
                      "write the difference images here (default: <render folder>/diff)");
    check->add_flag("--keep", chk->keep, "keep the scratch render when the check passes too");
    check->add_flag("--json", *json, "print the comparison as JSON");
    check->add_flag("--quiet", chk->quiet, "no progress lines");
    add_threshold_options(check, chk->thresholds);
    check->footer(
        "The record's --set overrides apply first, then this command's, so `--set "
        "bvh.builder=sweep` checks another builder against the recorded frames. --frames must "
        "name recorded frames; the default is all of them. Threshold flags replace the "
        "manifest's.");
    check->callback([chk, json, &exit_code] { exit_code = run_check(*chk, *json); });
}

}  // namespace reel
