// `reel render JOB.yaml`: render a job's frames to EXR files and stats.csv (renderer/frame_loop.h).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "renderer/cli/commands.h"
#include "renderer/frame_loop.h"
#include "renderer/job.h"

namespace reel {
namespace {

struct RenderOptions {
    std::string job;
    std::string frames;
    std::vector<std::string> sets;
    bool overwrite = false;
    bool resume = false;
    bool dry_run = false;
    bool quiet = false;
};

// "0, 1, 2, ..." on one line.
std::string frame_list_text(const std::vector<int>& frames) {
    std::string s;
    for (const int f : frames) s += (s.empty() ? "" : ", ") + std::to_string(f);
    return s;
}

void run_render(const RenderOptions& o) {
    Job job = load_job(o.job, o.sets);
    if (!o.frames.empty()) job.frames = parse_frame_range(o.frames);
    // Opening the scene is the last check before any output: a bad builtin key or a broken
    // file fails here, before a single file is written.
    const std::unique_ptr<Sequence> sequence = open_job_sequence(job);

    if (o.dry_run) {
        const std::vector<int> frames = job_frame_list(job, sequence->duration_s());
        job.frames.end = frames.empty() ? job.frames.start : frames.back();
        int existing = 0;
        for (const int f : frames) existing += std::filesystem::exists(frame_path(job, f));
        std::printf("%s", job_to_yaml(job).c_str());
        std::printf("# scene: %s\n", sequence->description().c_str());
        std::printf("# %zu frames: %s\n", frames.size(), frame_list_text(frames).c_str());
        std::printf("# %d of them exist in %s\n", existing, job.output.dir.c_str());
        return;
    }
    FrameLoopOptions options;
    options.overwrite = o.overwrite;
    options.resume = o.resume;
    options.quiet = o.quiet;
    render_job(job, *sequence, options);
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RenderOptions>();
    auto* cmd = app.add_subcommand(
        "render", "Render a job's frames: one EXR per frame and one stats.csv row per frame");
    cmd->add_option("job", o->job, "YAML job file (see configs/demo.yaml)")->required();
    cmd->add_option("--frames", o->frames,
                    "frames A-B[:step] (inclusive; replaces the job's frames: range)");
    cmd->add_option("--set", o->sets,
                    "override a job key, e.g. --set image.width=320 (repeatable; relative paths "
                    "resolve against the current folder)")
        ->allow_extra_args(false);
    auto* overwrite =
        cmd->add_flag("--overwrite", o->overwrite, "replace frames that exist already");
    cmd->add_flag("--resume", o->resume, "skip frames whose EXR exists (it is always complete)")
        ->excludes(overwrite);
    cmd->add_flag("--dry-run", o->dry_run,
                  "print the resolved job as YAML and the frame list; render nothing");
    cmd->add_flag("--quiet", o->quiet, "no per-frame lines and no summary");
    cmd->callback([o, &exit_code] {
        run_render(*o);
        exit_code = 0;
    });
}

}  // namespace reel
