#pragma once
// The golden-image clips: short renders (3-8 frames, 64x64..160x90, 1-4 spp) of every
// animating asset in ../shared/data, of every procedural clip and animated builtin mesh and of
// a per-frame OBJ sequence, each with the comparison thresholds its tests use and why.
// tests/golden/images/<clip>/ holds the committed EXRs; only
// `cmake --build <dir> --target golden-update` rewrites them.

#include <string>
#include <vector>

#include "renderer/compare/image_difference.h"
#include "renderer/job/job.h"

namespace reel::golden {

// When two images count as the same (renderer/compare/image_difference.h): a pixel differs
// when any channel (RGBA) is off by more than `pixel_threshold`; the images differ when more
// than `max_fraction` of the pixels differ or any channel is off by more than `max_error`.
inline CompareThresholds tolerance(double pixel_threshold, double max_fraction, double max_error) {
    CompareThresholds t;
    t.pixel_threshold = pixel_threshold;
    t.max_pixel_fraction = max_fraction;
    t.max_abs = max_error;
    return t;
}

struct GoldenClip {
    std::string name;      // folder under images/ and the test's parameter name
    std::string job_yaml;  // a job file without output: section (scene, frames, image, ...)
    // Re-render with the gpu builder against the committed golden (regressions).
    CompareThresholds golden;
    // The golden's middle frame against render_reference() (float device vs double CPU).
    CompareThresholds reference;
};

// The catalogue, in a fixed order.
const std::vector<GoldenClip>& golden_clips();

// The clip's job writing half-float EXRs to `out_dir` with `builder`; `extra` are more --set
// overrides (e.g. a frame range).
Job golden_job(const GoldenClip& clip, const std::string& out_dir,
               const std::string& builder = "gpu", const std::vector<std::string>& extra = {});

// The frame numbers the clip renders.
std::vector<int> golden_frames(const Job& job);

// images/<clip>/frame_NNNN.exr under `root`.
std::string golden_path(const std::string& root, const GoldenClip& clip, int frame);

}  // namespace reel::golden
