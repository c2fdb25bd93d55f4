// EXR and PNG frames: round trip through OpenImageIO, header attributes, temp + rename.

#include "renderer/batch/exr_writer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "kernels/host/error.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

// A w x h image whose every channel differs: values from 0 to ~4 with fractional parts, so
// half rounding shows.
Image test_image(int w, int h) {
    Image image{w, h, std::vector<float>(static_cast<std::size_t>(w) * h * 4)};
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
        image.rgba[i] = i % 4 == 3 ? (i / 4 % 3) * 0.5f : 0.0137f * static_cast<float>(i) + 0.001f;
    return image;
}

struct ReadBack {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;
};

ReadBack read_back(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
    ReadBack r;
    r.spec = in->spec();
    r.pixels.resize(static_cast<std::size_t>(r.spec.width) * r.spec.height * r.spec.nchannels);
    if (!in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data()))
        throw std::runtime_error("cannot read " + path + ": " + in->geterror());
    return r;
}

const std::vector<ExrAttribute> kAttributes = {{"reel:frame", 12},
                                               {"reel:time_s", 0.5f},
                                               {"reel:builder", std::string("gpu")},
                                               {"reel:sah_cost", 42.25f}};

TEST(ExrWriter, HalfRoundTripKeepsChannelsSizeValuesAndAttributes) {
    ScratchDir dir;
    const Image image = test_image(7, 5);
    const std::string path = dir / "frame_0012.exr";
    write_exr(path, image, kAttributes, ExrWriteOptions{});
    const ReadBack r = read_back(path);
    EXPECT_EQ(r.spec.width, 7);
    EXPECT_EQ(r.spec.height, 5);
    ASSERT_EQ(r.spec.nchannels, 4);
    EXPECT_EQ(r.spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(r.spec.alpha_channel, 3);
    EXPECT_EQ(r.spec.format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(r.spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(r.spec.get_int_attribute("reel:frame"), 12);
    EXPECT_EQ(r.spec.get_float_attribute("reel:time_s"), 0.5f);
    EXPECT_EQ(r.spec.get_string_attribute("reel:builder"), "gpu");
    EXPECT_EQ(r.spec.get_float_attribute("reel:sah_cost"), 42.25f);
    ASSERT_EQ(r.pixels.size(), image.rgba.size());
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        // Half has an 11-bit significand: relative error at most 2^-11.
        EXPECT_NEAR(r.pixels[i], image.rgba[i], std::abs(image.rgba[i]) * (1.0f / 2048) + 1e-7f)
            << "value " << i;
    }
    // Row 0 is the top row in both.
    EXPECT_NEAR(r.pixels[0], image.rgba[0], 1e-4f);
}

TEST(ExrWriter, FloatOptionIsExact) {
    ScratchDir dir;
    const Image image = test_image(3, 4);
    const std::string path = dir / "f.exr";
    write_exr(path, image, {}, ExrWriteOptions{.half = false});
    const ReadBack r = read_back(path);
    EXPECT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(r.pixels, image.rgba);
}

TEST(ExrWriter, LeavesNoTemporaryFileBehind) {
    ScratchDir dir;
    write_exr(dir / "a.exr", test_image(4, 4), kAttributes, {});
    write_png_preview(dir / "a.png", test_image(4, 4));
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"a.exr", "a.png"}));
    EXPECT_EQ(temporary_path("/x/a.exr").rfind("/x/a.exr.tmp-", 0), 0u);
}

TEST(ExrWriter, DoesNotOverwriteAnExistingFrameUnlessAsked) {
    ScratchDir dir;
    const std::string path = dir / "frame.exr";
    write_exr(path, test_image(2, 2), {{"reel:frame", 1}}, {});
    try {
        write_exr(path, test_image(2, 2), {{"reel:frame", 2}}, {});
        FAIL() << "overwrote an existing frame";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().path, path);
        EXPECT_NE(std::string(e.what()).find("exists already"), std::string::npos);
    }
    EXPECT_EQ(read_back(path).spec.get_int_attribute("reel:frame"), 1);
    write_exr(path, test_image(2, 2), {{"reel:frame", 3}}, ExrWriteOptions{.overwrite = true});
    EXPECT_EQ(read_back(path).spec.get_int_attribute("reel:frame"), 3);
    EXPECT_EQ(dir.list(), std::vector<std::string>{"frame.exr"});
}

TEST(ExrWriter, FailuresNameTheFileAndLeaveNothing) {
    ScratchDir dir;
    EXPECT_THROW(write_exr(dir / "missing/frame.exr", test_image(2, 2), {}, {}), Error);
    Image bad = test_image(2, 2);
    bad.rgba.pop_back();
    EXPECT_THROW(write_exr(dir / "bad.exr", bad, {}, {}), InternalError);
    EXPECT_TRUE(dir.list().empty());
}

TEST(ExrWriter, PngPreviewIsSrgbEncoded) {
    ScratchDir dir;
    Image image{2, 1, {0.0f, 0.5f, 1.0f, 1.0f, 4.0f, -1.0f, 0.0031308f, 0.5f}};
    write_png_preview(dir / "p.png", image);
    auto in = OIIO::ImageInput::open(dir / "p.png");
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().nchannels, 3);  // the preview drops alpha
    std::vector<unsigned char> px(6);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    // sRGB(0.5) = 0.7354 -> 188; out-of-range values clamp; sRGB(0.0031308) = 0.04045 -> 10.
    EXPECT_EQ(px, (std::vector<unsigned char>{0, 188, 255, 255, 0, 10}));
    EXPECT_FLOAT_EQ(linear_to_srgb(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(linear_to_srgb(0.0f), 0.0f);
    EXPECT_EQ(linear_to_srgb(std::nanf("")), 0.0f);
}

TEST(ExrWriter, PreviewSitsBesideItsExr) {
    EXPECT_EQ(preview_path("/out/frame_0007.exr"), "/out/frame_0007.png");
    EXPECT_EQ(preview_path("/out/a.b/f.exr"), "/out/a.b/f.png");
}

TEST(ExrWriter, SrgbPngKeepsTheBytesAndChecksTheSize) {
    ScratchDir dir;
    const std::vector<std::uint8_t> rgb = {1, 2, 3, 250, 251, 252};
    write_srgb_png(dir / "s.png", 1, 2, rgb);
    auto in = OIIO::ImageInput::open(dir / "s.png");
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 1);
    EXPECT_EQ(in->spec().height, 2);
    std::vector<std::uint8_t> px(6);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    EXPECT_EQ(px, rgb);
    EXPECT_THROW(write_srgb_png(dir / "t.png", 2, 2, rgb), InternalError);
    EXPECT_THROW(write_srgb_png(dir / "missing/t.png", 1, 2, rgb), Error);
    EXPECT_EQ(dir.list(), std::vector<std::string>{"s.png"});
}

}  // namespace
}  // namespace reel
