#pragma once
// probe_movie(): ffprobe's view of a movie reel wrote (movie.mp4, movie.gif), with every frame
// decoded and counted, so that tests check frame counts and rates as a player would see them.

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "renderer/util/run_program.h"

namespace reel::test {

// codec_name, width, height, pix_fmt, r_frame_rate and nb_read_frames of the first video stream.
inline std::map<std::string, std::string> probe_movie(const std::string& path) {
    const ProgramRun run =
        run_program(ExternalProgram{"ffprobe", "ffmpeg"},
                    {"-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                     "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames", "-of",
                     "default=noprint_wrappers=1", path});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    std::map<std::string, std::string> fields;
    std::stringstream lines(run.output);
    for (std::string line; std::getline(lines, line);) {
        const std::size_t eq = line.find('=');
        if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
    }
    return fields;
}

}  // namespace reel::test
