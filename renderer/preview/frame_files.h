#pragma once
// The frames a movie is made of: each frame's number, its EXR and the PNG preview beside it,
// in frame order. `reel render` knows its frame list; `reel preview` finds the frames of a
// finished render by the job's file name pattern (output.pattern).

#include <string>
#include <vector>

#include "renderer/job/job.h"

namespace reel {

struct FrameFile {
    int frame = 0;
    std::string exr;  // the frame as rendered
    std::string png;  // its sRGB preview (preview_path()); may not exist yet
};

// The job's `frames` (its frame list, ascending), each of which must have its EXR on disk;
// throws Error naming the first missing EXR.
std::vector<FrameFile> job_frame_files(const Job& job, const std::vector<int>& frames);

// The EXRs in `dir` whose names `pattern` (output.pattern, e.g. frame_%04d.exr) produces
// exactly, ascending by frame number; gaps are fine. Throws Error naming the folder and the
// pattern when there are none, or when the folder does not exist.
std::vector<FrameFile> find_frame_files(const std::string& dir, const std::string& pattern);

// The frame rate the frames were rendered at, from the reel:frame and reel:time_s attributes
// that the frame loop writes into every EXR (time = frame / fps), rounded to 1/1000; 24 when
// no frame but frame 0 is there (one still frame has no rate). Throws Error naming the EXR when
// a frame's header lacks them (a frame not rendered by reel: pass the rate instead).
double frame_rate_from_headers(const std::vector<FrameFile>& frames);

}  // namespace reel
