#pragma once
// The frames of a render's output folder by the job's file name pattern (output.pattern): the
// one finder behind `reel compare --pattern` (renderer/compare/frame_files.h) and
// `reel preview` (renderer/preview/frame_files.h), each of which words its own errors.

#include <map>
#include <string>

namespace reel {

// Frame number -> path.
using FrameFiles = std::map<int, std::string>;

// The files in `dir` whose names `pattern` (e.g. frame_%04d.exr) writes exactly, by frame
// number; gaps are fine, and none found is an empty map. FramePattern is the OBJ sequences'
// scanner: shot_%04d_v2.exr reads its number where the pattern puts it, so frame_7.exr is no
// frame of frame_%04d.exr and a temporary (.tmp-<host>-<pid>) is none of any pattern.
FrameFiles frames_named(const std::string& dir, const std::string& pattern);

}  // namespace reel
