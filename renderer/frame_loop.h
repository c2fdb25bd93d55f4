#pragma once
// The frame loop behind `reel render`: per frame, evaluate the sequence, upload the triangles,
// build the BVH on the device, trace, and hand the image to the writer thread, which writes the
// EXR (and PNG preview) and the CSV row while the next frame renders.

#include <cstdio>
#include <string>
#include <vector>

#include "renderer/job.h"
#include "sequences/sequence.h"

namespace reel {

struct FrameLoopOptions {
    bool overwrite = false;        // replace existing frames; else an existing frame is an Error
    bool resume = false;           // skip frames whose EXR exists (complete, thanks to the rename)
    bool quiet = false;            // no per-frame lines and no summary
    std::FILE* log = stdout;       // per-frame lines and the summary
    std::FILE* warnings = stderr;  // "warning: ..." lines (device fallback, old CSV)
    std::size_t queue_capacity = 2;  // frames waiting for the writer at most
};

struct FrameLoopSummary {
    int frames = 0;  // in the job's frame list
    int rendered = 0;
    int skipped = 0;                              // by --resume
    double total_s = 0;                           // wall time of the loop
    double mean_build_ms = 0, mean_trace_ms = 0;  // over rendered frames
    double mean_total_ms = 0;
    std::string device;  // "" when nothing was rendered

    // "rendered 48 of 48 frames (0 skipped) in 95.2 s: build 11.2 ms, trace 1534.0 ms ..."
    std::string line() const;
};

// The camera frame `scene` is rendered with: the job's explicit camera, else the scene's own,
// else one that frames the scene's bounds.
Camera resolve_camera(const Job& job, const FrameScene& scene);

// Renders the job's frames. Everything that can be checked up front is, before the device is
// touched: the scene opens, the frame list, existing frames (Error naming the first existing
// file unless overwrite or resume). Writer-thread errors propagate to the caller.
FrameLoopSummary render_job(const Job& job, const FrameLoopOptions& options);

// The same with a sequence that is already open (tests, and callers that opened it to list
// the frames).
FrameLoopSummary render_job(const Job& job, const Sequence& sequence,
                            const FrameLoopOptions& options);

// open_sequence(job.scene) with the job's animation and camera choice, and errors located at
// the job's `scene` key.
std::unique_ptr<Sequence> open_job_sequence(const Job& job,
                                            std::vector<std::string>* warnings = nullptr);

}  // namespace reel
