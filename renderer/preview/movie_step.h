#pragma once
// The step after the frames (output.movie, `reel preview`): the PNG previews that are missing
// or older than their EXR are made from the EXRs, then the contact sheet, movie.mp4 and
// movie.gif, each reported on the progress line. It only reads the EXRs, and each file it
// writes appears whole or not at all, so a failure here loses nothing of the render.

#include <string>
#include <vector>

#include "renderer/batch/progress.h"
#include "renderer/job/job.h"
#include "renderer/preview/frame_files.h"

namespace reel {

// The files the step writes into its folder.
inline constexpr const char* kMovieMp4Name = "movie.mp4";
inline constexpr const char* kMovieGifName = "movie.gif";
inline constexpr const char* kContactSheetName = "contact_sheet.png";

struct MovieStep {
    MovieOutput what;     // which files, and the contact sheet's k
    double fps = 24.0;    // the movie's frames a second: the job's fps
    std::string out_dir;  // where the files go (created when missing)
};

// Checks what `what` needs, before any work: ffmpeg for an mp4 or a gif, a font for the
// contact sheet. Throws the Error that names the Debian package to install.
void check_movie_tools(const MovieOutput& what);

// The files the step writes, in the order it writes them.
std::vector<std::string> movie_step_outputs(const MovieStep& step);

// Whether every file of the step exists and is at least as new as every frame's EXR and as
// `settings_file` (the job file, whose output.movie the step follows): nothing has changed
// since the step last ran, e.g. because a concurrent render's last process made it.
bool movie_is_up_to_date(const std::vector<FrameFile>& frames, const MovieStep& step,
                         const std::string& settings_file);

// Runs the step over `frames` (not empty; in frame order) and returns the paths written.
std::vector<std::string> make_movie(const std::vector<FrameFile>& frames, const MovieStep& step,
                                    Progress& progress);

}  // namespace reel
