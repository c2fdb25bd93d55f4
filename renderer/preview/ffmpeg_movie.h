#pragma once
// movie.mp4 and movie.gif, encoded by ffmpeg (Debian's ffmpeg package) run as a child process
// (renderer/util/run_program.h) from the frames' PNG previews: one video frame per rendered
// frame, in frame order, at the job's frame rate. Frame numbers may have gaps (a frames.step,
// a partial render): ffmpeg reads the previews through a temporary folder of links numbered
// 0, 1, 2, ... The movie is written under a temporary name and renamed, so a failed or
// interrupted encode leaves the previous movie, or none, never half of one.

#include <string>
#include <vector>

#include "renderer/preview/frame_files.h"
#include "renderer/util/run_program.h"

namespace reel {

inline constexpr ExternalProgram kFfmpeg{"ffmpeg", "ffmpeg"};

enum class MovieFormat {
    mp4,  // H.264 (libx264), yuv420p: plays everywhere; needs an even width and height
    gif,  // an animated GIF with one palette made for the whole clip
};

// A frame rate as ffmpeg reads it and the progress line shows it: "24", "23.976".
std::string frame_rate_text(double fps);

// "mp4" or "gif", the file extension and ffmpeg's muxer name.
const char* movie_format_name(MovieFormat format);

// ffmpeg's arguments that encode the numbered PNGs `input_pattern` (e.g. dir/%06d.png, from 0)
// of width x height pixels at `fps` into `output` as `format`. An mp4 of odd width or height is
// padded to even by repeating the last column or row (H.264's 4:2:0 needs even sizes).
std::vector<std::string> ffmpeg_movie_arguments(MovieFormat format,
                                                const std::string& input_pattern, int width,
                                                int height, double fps, const std::string& output);

// Encodes `frames` (their PNG previews must exist and share one size) into `path`. Throws Error
// when ffmpeg is missing ("install the Debian package ffmpeg"), when a preview cannot be read or
// differs in size, or when ffmpeg fails (with the end of its output).
void write_movie(MovieFormat format, const std::vector<FrameFile>& frames, double fps,
                 const std::string& path);

}  // namespace reel
