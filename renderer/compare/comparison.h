#pragma once
// Two renders compared frame by frame: what `reel compare A B` and `reel golden check` compute
// and print. A and B are two EXR files or two output folders, whose frames are matched by
// number (frame_files.h); a frame on one side only fails the comparison.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "renderer/compare/frame_files.h"
#include "renderer/compare/image_difference.h"

namespace reel {

struct CompareOptions {
    CompareThresholds thresholds;
    std::string pattern;    // folders: only frames named by this output.pattern ("" any)
    std::string diff_dir;   // "" none; else a false-colour difference PNG per compared frame
    double diff_scale = 0;  // the difference shown at the top of the colour map; <= 0: each
                            // frame's own largest difference
    bool diff_failing_only = false;  // difference images only for frames that fail
    // A frame that cannot be read fails with the reader's error instead of throwing it (two
    // folders: the other frames are still compared). compare_renders() sets it for folders.
    bool unreadable_frames_fail = false;
};

struct FrameComparison {
    int frame = 0;  // -1 when two single files without frame numbers are compared
    std::string a, b;
    ImageDifference difference;
    std::vector<std::string> failures;  // threshold_failures(); empty: the frame passes
    std::string difference_image;       // written to CompareOptions::diff_dir, else ""
    double difference_scale = 0;
};

struct Comparison {
    std::string a, b;  // as given
    CompareThresholds thresholds;
    std::vector<FrameComparison> frames;  // present on both sides, by frame number
    FrameFiles only_in_a, only_in_b;

    bool passed() const;
    std::vector<int> failing_frames() const;
};

// Compares two files, or two folders frame by frame. Throws Error naming the path when a side
// does not exist, is not an image or a folder of frames, or when one is a file and the other a
// folder; what differs is in the result, not thrown.
Comparison compare_renders(const std::string& a, const std::string& b,
                           const CompareOptions& options);

// The same over frames already found (reel golden check compares only the frames it renders).
Comparison compare_frames(const std::string& a, const FrameFiles& frames_a, const std::string& b,
                          const FrameFiles& frames_b, const CompareOptions& options);

// A table, a row per frame and a line per frame on one side only, then the verdict:
//   frame      rmse       max   psnr dB   over %  NaN/Inf A  NaN/Inf B  result
//      12  2.10e-03  3.10e-02     53.56    0.195        0/0        0/0  FAIL: rmse ...
std::string comparison_table(const Comparison& comparison);

// Everything in the table, for scripts; an infinite PSNR (identical images) is null.
nlohmann::json comparison_json(const Comparison& comparison);

}  // namespace reel
