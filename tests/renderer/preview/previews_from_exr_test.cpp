// PNG previews made from EXRs after the render: the frame writer's own encoding, only where the
// preview is missing or older than its EXR, and the EXRs only read.

#include "renderer/preview/previews_from_exr.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/renderer/preview/preview_fixtures.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

TEST(PreviewsFromExr, SameBytesAsTheFrameWriterWouldWrite) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {3}, 5, 3, 24, false);
    // A gradient, so the sRGB curve is exercised beyond one colour.
    Image image = test::frame_image(3, 5, 3);
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        if (i % 4 != 3)
            image.rgba[i] = static_cast<float>(i) / static_cast<float>(image.rgba.size());
    write_exr(dir / "frame_0003.exr", image, {}, ExrWriteOptions{.half = false, .overwrite = true});

    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    make_preview(frames.at(0));
    write_png_preview(dir / "direct.png", image);
    const test::Pixels made = test::read_pixels(frames[0].png),
                       direct = test::read_pixels(dir / "direct.png");
    EXPECT_EQ(made.width, 5);
    EXPECT_EQ(made.height, 3);
    EXPECT_EQ(made.rgb, direct.rgb);
}

TEST(PreviewsFromExr, StaleMeansMissingOrOlderThanTheExr) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 1, 2}, 4, 2, 24, true);
    fs::remove(dir / "frame_0001.png");
    const auto exr_time = fs::last_write_time(dir / "frame_0002.exr");
    fs::last_write_time(dir / "frame_0002.png", exr_time - std::chrono::seconds(10));
    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    const std::vector<FrameFile> stale = stale_previews(frames);
    ASSERT_EQ(stale.size(), 2u);
    EXPECT_EQ(stale[0].frame, 1);
    EXPECT_EQ(stale[1].frame, 2);

    const std::string exr_bytes = test::read_text(dir / "frame_0001.exr");
    for (const FrameFile& f : stale) make_preview(f);
    EXPECT_TRUE(stale_previews(frames).empty());
    EXPECT_EQ(test::read_text(dir / "frame_0001.exr"), exr_bytes);
    EXPECT_EQ(fs::last_write_time(dir / "frame_0002.exr"), exr_time);
}

TEST(PreviewsFromExr, UnreadableExrIsAnErrorNamingIt) {
    ScratchDir dir;
    dir.write("frame_0000.exr", "not an exr");
    const FrameFile frame{0, dir / "frame_0000.exr", dir / "frame_0000.png"};
    EXPECT_EQ(stale_previews({frame}).size(), 1u);
    EXPECT_EQ(test::error_text([&] { make_preview(frame); }).rfind(frame.exr + ": cannot read", 0),
              0u);
    EXPECT_FALSE(fs::exists(frame.png));
}

}  // namespace
}  // namespace reel
