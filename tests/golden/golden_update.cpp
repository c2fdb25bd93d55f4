// reel_golden_update [CLIP...]: re-renders the golden clips (all, or the named ones) with the
// gpu builder and rewrites tests/golden/images/<clip>/. Run it only on purpose, through
// `cmake --build <build> --target golden-update`, after checking that a change of the images
// is intended; then look at the new frames and commit them. The tests never call this.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/batch/exr_writer.h"
#include "renderer/batch/frame_loop.h"
#include "tests/golden/golden_clips.h"
#include "tests/golden/image_compare.h"

namespace fs = std::filesystem;

namespace reel::golden {
namespace {

Image to_image(const OIIO::ImageBuf& buf) {
    Image image;
    image.width = buf.spec().width;
    image.height = buf.spec().height;
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgba.data());
    return image;
}

// Renders `clip` through the frame loop (the path the tests check) into a scratch folder,
// then writes each frame again without the timing attributes, so that a regenerated golden
// changes in git only where its pixels do.
std::uintmax_t update(const GoldenClip& clip, const fs::path& root, const fs::path& scratch) {
    const fs::path out = scratch / clip.name;
    const Job job = golden_job(clip, out.string());
    FrameLoopOptions options;
    options.quiet = true;
    options.overwrite = true;
    render_job(job, options);
    const fs::path folder = root / "images" / clip.name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    std::uintmax_t bytes = 0;
    for (const int f : golden_frames(job)) {
        const Image image = to_image(read_float_image(frame_path(job, f)));
        const std::string path = golden_path(root.string(), clip, f);
        write_exr(path, image, {{"reel:golden_clip", clip.name}, {"reel:frame", f}},
                  ExrWriteOptions{true, true});
        bytes += fs::file_size(path);
    }
    std::printf("%-34s %3zu frames %8ju bytes\n", clip.name.c_str(), golden_frames(job).size(),
                bytes);
    return bytes;
}

}  // namespace
}  // namespace reel::golden

int main(int argc, char** argv) {
    using namespace reel::golden;
    try {
        const fs::path root = fs::path(REEL_SOURCE_DIR) / "tests" / "golden";
        const std::vector<std::string> names(argv + 1, argv + argc);
        for (const std::string& n : names) {
            const auto& clips = golden_clips();
            if (std::none_of(clips.begin(), clips.end(),
                             [&](const GoldenClip& c) { return c.name == n; }))
                throw reel::Error("unknown golden clip '" + n + "'");
        }
        const fs::path scratch =
            fs::temp_directory_path() / ("reel_golden_update_" + std::to_string(::getpid()));
        std::uintmax_t total = 0;
        for (const GoldenClip& clip : golden_clips())
            if (names.empty() || std::find(names.begin(), names.end(), clip.name) != names.end())
                total += update(clip, root, scratch);
        fs::remove_all(scratch);
        std::printf("total %ju bytes in %s\n", total, (root / "images").c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
