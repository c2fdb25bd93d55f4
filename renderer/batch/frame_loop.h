#pragma once
// The frame loop behind `reel render`: per frame, evaluate the sequence, upload the triangles,
// build the BVH on the device, trace, and hand the image to the writer thread, which writes the
// EXR (and PNG preview) and the CSV row while the next frame renders.

#include <atomic>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "renderer/batch/shard.h"
#include "renderer/job/job.h"
#include "sequences/sequence.h"

namespace reel {

struct FrameLoopOptions {
    bool overwrite = false;        // replace existing frames; else an existing frame is an Error
    bool resume = false;           // skip frames whose EXR exists (complete, thanks to the rename)
    bool quiet = false;            // no per-frame lines and no summary
    std::FILE* log = stdout;       // per-frame lines and the summary
    std::FILE* warnings = stderr;  // "warning: ..." lines (device fallback, old CSV)
    bool tty = false;              // `log` is a terminal: progress is one line updated in place
    // Render only this shard's frames, with the statistics in the shard's own file
    // (shard_stats_name()); without it, the whole frame list and output.stats.
    std::optional<Shard> shard;
    // Checked before each frame: non-zero (a signal number, see interrupt.h) stops the loop
    // after the frame in flight, which is still written; frames on disk stay whole and the CSV
    // lists exactly them. Null: never stops.
    const std::atomic<int>* stop = nullptr;
    std::size_t queue_capacity = 2;  // frames waiting for the writer at most
};

struct FrameLoopSummary {
    int frames = 0;  // in the job's frame list (the shard's, with a shard)
    int rendered = 0;
    int skipped = 0;          // by --resume: their EXR exists
    int taken_by_others = 0;  // by --resume: another live process holds their claim
    int rows_restored = 0;    // by --resume: rows of finished frames given back from the EXR
    int previews_made = 0;    // by --resume: previews of finished frames made from the EXR
    int left = 0;             // not rendered because the loop was stopped
    int stop_signal = 0;      // what FrameLoopOptions::stop held when it stopped the loop, else 0
    double total_s = 0;       // wall time of the loop
    // Over rendered frames, in ms (build and trace are device times, see FrameStats).
    double mean_build_ms = 0, median_build_ms = 0, max_build_ms = 0;
    double mean_trace_ms = 0, median_trace_ms = 0, max_trace_ms = 0;
    double mean_total_ms = 0;  // wall time per rendered frame, setup included
    double mean_sah_cost = 0;
    std::string device;      // "" when nothing was rendered
    std::string stats_path;  // the CSV written

    // "rendered 48 of 48 frames (0 skipped) in 95.2 s: mean build 11.2 ms, trace 1534.0 ms ..."
    std::string line() const;
    // line(), then (with rendered frames) the build and trace mean/median/max and the mean SAH
    // cost, one line each.
    std::string text() const;
};

// The camera frame `scene` is rendered with: the job's explicit camera, else the scene's own,
// else one that frames the scene's bounds.
Camera resolve_camera(const Job& job, const FrameScene& scene);

// Renders the job's frames. Everything that can be checked up front is, before the device is
// touched: the scene opens, the frame list, existing frames (Error naming the first existing
// file unless overwrite or resume). Writer-thread errors propagate to the caller.
//
// A frame's output appears in one order: the EXR (through a temporary name), its preview, its
// stats.csv row, each on disk before the next is begun. Each frame is claimed
// (frame_claim.h) before it is evaluated and until its row is written. With resume, frames
// finished by a killed render are completed first (finished_frames.h), and a frame that
// another live process has claimed is left to it: any number of processes may resume one job
// into one folder at once, and each frame is rendered by one of them. Without resume, a
// frame claimed by another process is an Error.
FrameLoopSummary render_job(const Job& job, const FrameLoopOptions& options);

// The same with a sequence that is already open (tests, and callers that opened it to list
// the frames).
FrameLoopSummary render_job(const Job& job, const Sequence& sequence,
                            const FrameLoopOptions& options);

// The frames of `frames` that are not finished: no EXR yet, or a live process holds the claim
// (it is still writing the frame's preview or row). What output.movie waits for.
std::vector<int> unfinished_frames(const Job& job, const std::vector<int>& frames);

// open_sequence(job.scene) with the job's animation and camera choice, and errors located at
// the job's `scene` key.
std::unique_ptr<Sequence> open_job_sequence(const Job& job,
                                            std::vector<std::string>* warnings = nullptr);

}  // namespace reel
