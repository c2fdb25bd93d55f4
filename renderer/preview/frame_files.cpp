#include "renderer/preview/frame_files.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/exr_writer.h"
#include "renderer/job/frame_files.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

FrameFile frame_file(int frame, const std::string& exr) { return {frame, exr, preview_path(exr)}; }

}  // namespace

std::vector<FrameFile> job_frame_files(const Job& job, const std::vector<int>& frames) {
    std::vector<FrameFile> files;
    for (const int f : frames) {
        const std::string exr = frame_path(job, f);
        if (!fs::is_regular_file(exr)) throw Error(FileLoc{exr}, "the frame is missing");
        files.push_back(frame_file(f, exr));
    }
    return files;
}

std::vector<FrameFile> find_frame_files(const std::string& dir, const std::string& pattern) {
    if (!fs::is_directory(dir)) throw Error(FileLoc{dir}, "no such folder");
    // Exactly the names the pattern writes, as `reel compare --pattern` finds them.
    std::vector<FrameFile> files;
    for (const auto& [frame, exr] : frames_named(dir, pattern))
        files.push_back(frame_file(frame, exr));
    if (files.empty())
        throw Error(FileLoc{dir}, "no frames named " + pattern +
                                      " (a render's output.dir; use --pattern for another "
                                      "output.pattern)");
    return files;
}

double frame_rate_from_headers(const std::vector<FrameFile>& frames) {
    for (const FrameFile& f : frames) {
        if (f.frame == 0) continue;  // time 0 says nothing about the rate
        auto in = OIIO::ImageInput::open(f.exr);
        if (!in) throw Error(FileLoc{f.exr}, "cannot read: " + OIIO::geterror());
        const OIIO::ImageSpec& spec = in->spec();
        const float time_s = spec.get_float_attribute("reel:time_s", -1.0f);
        if (spec.get_int_attribute("reel:frame", -1) != f.frame || !(time_s > 0.0f))
            throw Error(FileLoc{f.exr},
                        "no reel:frame and reel:time_s attributes to take the frame rate from "
                        "(give it with --fps)");
        return std::round(f.frame / static_cast<double>(time_s) * 1000.0) / 1000.0;
    }
    return 24.0;
}

}  // namespace reel
