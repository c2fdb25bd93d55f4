#pragma once
// Finding the frames of a render's output folder by number, so that two folders (two renders,
// or a render and its goldens) are compared frame by frame however their files are named.

#include <string>

#include "renderer/job/frame_files.h"

namespace reel {

// The frame number a file name ends in before ".exr" (any case: "frame_0012.exr" -> 12,
// "shot.-3.EXR" -> -3); false when it ends in no number.
bool frame_number_of(const std::string& file_name, int& frame);

// Every EXR in `dir` that is a frame: a name `pattern` (a job's output.pattern such as
// "frame_%04d.exr" or "shot_%04d_v2.exr") writes, when it is not empty, else any name ending in
// a frame number before ".exr". Temporaries
// ("*.exr.tmp-PID", written by the frame writer) are not frames. Throws Error naming `dir` when
// it is not a readable folder, when it holds no frame, or when two files carry the same number
// (two sequences in one folder: pass the pattern).
FrameFiles frames_in_folder(const std::string& dir, const std::string& pattern = "");

}  // namespace reel
