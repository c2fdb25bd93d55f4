// `reel render JOB.yaml`: render a job's frames to EXR files and stats.csv
// (renderer/batch/frame_loop.h), then the job's output.movie (renderer/preview/movie_step.h).

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "renderer/batch/file_lock.h"
#include "renderer/batch/frame_loop.h"
#include "renderer/batch/interrupt.h"
#include "renderer/batch/progress.h"
#include "renderer/batch/shard.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/run_app.h"
#include "renderer/job/job.h"
#include "renderer/preview/frame_files.h"
#include "renderer/preview/movie_step.h"

namespace reel {
namespace {

struct RenderOptions {
    std::string program = "reel";  // argv[0], for the resume command
    std::string job;
    std::string frames;
    std::string shard;
    std::string shard_mode = "round-robin";
    std::vector<std::string> sets;
    bool overwrite = false;
    bool resume = false;
    bool dry_run = false;
    bool quiet = false;
};

// `word` as one shell word: as it is when that is safe, else in single quotes.
std::string shell_word(const std::string& word) {
    const bool safe = !word.empty() && word.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-+=/.,:@%") == std::string::npos;
    if (safe) return word;
    std::string q = "'";
    for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The command that picks up an interrupted render where it stopped: the same job, frames,
// shard and overrides, with --resume instead of --overwrite.
std::string resume_command(const RenderOptions& o) {
    std::vector<std::string> words = {o.program, "render", o.job};
    if (!o.frames.empty()) words.insert(words.end(), {"--frames", o.frames});
    if (!o.shard.empty()) {
        words.insert(words.end(), {"--shard", o.shard});
        if (o.shard_mode != "round-robin")
            words.insert(words.end(), {"--shard-mode", o.shard_mode});
    }
    for (const std::string& s : o.sets) words.insert(words.end(), {"--set", s});
    if (o.quiet) words.push_back("--quiet");
    words.push_back("--resume");
    std::string text;
    for (const std::string& w : words) text += (text.empty() ? "" : " ") + shell_word(w);
    return text;
}

// The exit code of a render whose frames and stats.csv are complete but whose movie step
// (output.movie) failed: the render need not run again, only `reel preview`.
constexpr int kMovieFailedExitCode = 3;

// output.movie after a complete render, over the job's whole frame list (frames skipped by
// --resume included). Its errors become one line that says the frames are safe and how to make
// the movie again, with exit code 3.
void make_job_movie(const Job& job, const std::vector<FrameFile>& files, const MovieStep& step,
                    const RenderOptions& o) {
    Progress progress(stdout, ::isatty(::fileno(stdout)) == 1, o.quiet, 0);
    try {
        make_movie(files, step, progress);
    } catch (const std::exception& e) {
        std::string again = "reel preview " + shell_word(job.output.dir);
        if (job.output.pattern != JobOutput{}.pattern)
            again += " --pattern " + shell_word(job.output.pattern);
        throw ExitCodeError(kMovieFailedExitCode,
                            std::string(e.what()) + "; the " + std::to_string(files.size()) +
                                " frames and " + job.output.stats +
                                " are complete (make the movie again with: " + again + ")");
    }
}

// output.movie when every frame of the job is finished, made once however many processes
// resume the job into the folder: whichever finds every frame finished takes the folder's
// movie lock and makes the movie, unless the movie files are already newer than every frame
// and the job file (another process made them). Frames still rendered elsewhere are no failure:
// their process makes the movie when it finishes them.
void make_job_movie_once(const Job& job, const Sequence& sequence, const RenderOptions& o) {
    const std::vector<int> frames = job_frame_list(job, sequence.duration_s());
    if (const std::vector<int> unfinished = unfinished_frames(job, frames); !unfinished.empty()) {
        if (!o.quiet)
            std::printf(
                "output.movie: not made here: %zu frames (%s) are still being rendered by "
                "other processes, and the last of them to finish makes it\n",
                unfinished.size(), frame_list_text(unfinished).c_str());
        return;
    }
    // Not waiting: a process that holds the lock makes the movie of these same frames.
    const FileLock lock((std::filesystem::path(job.output.dir) / "movie.lock").string(),
                        FileLock::Wait::no);
    if (!lock.locked()) {
        if (!o.quiet) std::printf("output.movie: being made by another process\n");
        return;
    }
    const std::vector<FrameFile> files = job_frame_files(job, frames);
    const MovieStep step{*job.output.movie, job.fps, job.output.dir};
    if (movie_is_up_to_date(files, step, job.path)) {
        if (!o.quiet)
            std::printf("output.movie: up to date, made after the last frame was written\n");
        return;
    }
    make_job_movie(job, files, step, o);
}

// Returns the exit code: 0, 128 + signal when a signal stopped the render, or 3 when the movie
// step failed after a complete render.
int run_render(const RenderOptions& o) {
    Job job = load_job(o.job, o.sets);
    if (!o.frames.empty()) job.frames = parse_frame_range(o.frames);
    std::optional<Shard> shard;
    if (!o.shard.empty()) shard = parse_shard(o.shard, parse_shard_mode(o.shard_mode));
    // Opening the scene is the last check before any output: a bad builtin key or a broken
    // file fails here, before a single file is written.
    std::vector<std::string> scene_warnings;
    const std::unique_ptr<Sequence> sequence = open_job_sequence(job, &scene_warnings);
    print_scene_warnings(scene_warnings, stderr);

    if (o.dry_run) {
        const std::vector<int> all = job_frame_list(job, sequence->duration_s());
        job.frames.end = all.empty() ? job.frames.start : all.back();
        const std::vector<int> frames = shard ? shard_frames(all, *shard) : all;
        int existing = 0;
        for (const int f : frames) existing += std::filesystem::exists(frame_path(job, f));
        std::printf("%s", job_to_yaml(job).c_str());
        std::printf("# scene: %s\n", sequence->description().c_str());
        if (shard)
            std::printf("# shard %d of %d (%s) of %zu frames; statistics in %s\n", shard->index,
                        shard->count, shard_mode_name(shard->mode), all.size(),
                        shard_stats_name(job.output.stats, *shard).c_str());
        std::printf("# %zu frames: %s\n", frames.size(), frame_list_text(frames).c_str());
        std::printf("# %d of them exist in %s\n", existing, job.output.dir.c_str());
        return 0;
    }
    // A shard makes no movie (it has only some of the frames); otherwise the tools the movie
    // needs are checked now, not after hours of rendering.
    const bool movie = job.output.movie && !shard;
    if (movie) check_movie_tools(*job.output.movie);
    FrameLoopOptions options;
    options.overwrite = o.overwrite;
    options.resume = o.resume;
    options.quiet = o.quiet;
    options.tty = ::isatty(::fileno(stdout)) == 1;
    options.shard = shard;
    options.stop = &install_interrupt_handlers();
    const FrameLoopSummary summary = render_job(job, *sequence, options);
    if (summary.stop_signal == 0) {
        if (movie) make_job_movie_once(job, *sequence, o);
        if (job.output.movie && shard && !o.quiet)
            std::printf(
                "output.movie: not made by a shard; run `reel preview %s` once every "
                "shard is done\n",
                shell_word(job.output.dir).c_str());
        return 0;
    }
    // Printed even with --quiet: the user must learn that the render is not complete.
    std::fprintf(stderr,
                 "interrupted by %s: %d of %d frames rendered now, %d left; every frame on disk "
                 "is complete and %s lists them\nresume with: %s\n",
                 signal_name(summary.stop_signal), summary.rendered, summary.frames, summary.left,
                 summary.stats_path.c_str(), resume_command(o).c_str());
    std::fflush(stderr);
    return interrupted_exit_code(summary.stop_signal);
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<RenderOptions>();
    auto* cmd = app.add_subcommand(
        "render", "Render a job's frames: one EXR per frame and one stats.csv row per frame");
    cmd->footer(
        "Ctrl-C or SIGTERM stops after the frame in flight (a second one stops at once): every "
        "frame on disk is complete, the CSV lists exactly those frames, the command to resume is "
        "printed, and the exit code is 130 (SIGINT) or 143 (SIGTERM). With output.movie the "
        "movie is made once every frame and stats.csv are on disk (ffmpeg is checked first); if "
        "that step fails, the frames are kept and the exit code is 3.");
    cmd->add_option("job", o->job, "YAML job file (see configs/demo.yaml)")->required();
    cmd->add_option("--frames", o->frames,
                    "frames A-B[:step] (inclusive; replaces the job's frames: range)");
    cmd->add_option("--shard", o->shard,
                    "I/N: render only shard I (0-based) of N of the frame list, with the "
                    "statistics in stats.shard-I-of-N.csv; `reel stats merge` combines them");
    cmd->add_option("--shard-mode", o->shard_mode,
                    "how --shard splits the frames: round-robin (default; shard I takes list "
                    "positions I, I+N, I+2N, ... so shards load evenly) or blocks (one contiguous "
                    "run of frames per shard)")
        ->check(CLI::IsMember({"round-robin", "blocks"}));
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
    cmd->add_flag("--quiet", o->quiet, "no progress and no summary (errors and warnings only)");
    cmd->callback([o, cmd, &exit_code] {
        o->program = cmd->get_parent()->get_name();
        if (o->program.empty()) o->program = "reel";
        exit_code = run_render(*o);
    });
}

}  // namespace reel
