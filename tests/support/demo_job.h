#pragma once
// Files the batch tests write and read: a small job over the demo clip, and the frames that a
// statistics CSV lists.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "renderer/batch/stats_csv.h"
#include "tests/support/scratch_dir.h"

namespace reel::test {

// The YAML of a job over builtin:demo at a quarter of its detail: frames 0 to frames - 1 at
// width x height and `spp`, written into `out_dir` (relative to the job file).
inline std::string demo_job_yaml(int frames, int width, int height, int spp,
                                 const std::string& out_dir = "out") {
    std::ostringstream yaml;
    yaml << "scene: builtin:demo:detail=0.25\n"
         << "frames: {start: 0, end: " << frames - 1 << "}\n"
         << "image: {width: " << width << ", height: " << height << ", spp: " << spp << "}\n"
         << "output: {dir: " << out_dir << "}\n";
    return yaml.str();
}

// The frames a statistics CSV lists, row by row; a header other than stats_csv_header()
// fails the test.
inline std::vector<int> csv_frames(const std::string& path) {
    std::stringstream ss(read_text(path));
    std::string line;
    std::getline(ss, line);
    EXPECT_EQ(line, stats_csv_header());
    std::vector<int> frames;
    while (std::getline(ss, line)) frames.push_back(std::stoi(line));
    return frames;
}

}  // namespace reel::test
