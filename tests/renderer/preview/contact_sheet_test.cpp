// The contact sheet: how many thumbnails and in what grid, the pixels of each thumbnail, the
// frame numbers burnt in, and the font it needs.

#include "renderer/preview/contact_sheet.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "renderer/preview/label_font.h"
#include "tests/renderer/preview/preview_fixtures.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

using test::ScratchDir;

TEST(ContactSheet, DefaultEveryKeepsTheSheetTo24Thumbnails) {
    EXPECT_EQ(default_contact_sheet_every(1), 1);
    EXPECT_EQ(default_contact_sheet_every(24), 1);
    EXPECT_EQ(default_contact_sheet_every(25), 2);
    EXPECT_EQ(default_contact_sheet_every(48), 2);
    EXPECT_EQ(default_contact_sheet_every(49), 3);
    for (int n = 1; n <= 2000; ++n) {
        const ContactSheetLayout l = contact_sheet_layout(n, 64, 36, 0);
        ASSERT_LE(l.thumbnails, kContactSheetMaxThumbnails) << n;
        // The smallest such k: one less would be too many.
        if (l.every > 1) {
            ASSERT_GT((n + l.every - 2) / (l.every - 1), 24) << n;
        }
        if (n > 24) {
            ASSERT_GE(l.thumbnails, 13) << n;
        }
    }
}

TEST(ContactSheet, LayoutOfTheDemo) {
    // make demo: 48 frames at 640x360.
    const ContactSheetLayout l = contact_sheet_layout(48, 640, 360, 0);
    EXPECT_EQ(l.every, 2);
    EXPECT_EQ(l.thumbnails, 24);
    EXPECT_EQ(l.columns, 5);
    EXPECT_EQ(l.rows, 5);
    EXPECT_EQ(l.thumbnail_width, 240);
    EXPECT_EQ(l.thumbnail_height, 135);
    EXPECT_EQ(l.width, 5 * (240 + 4) + 4);
    EXPECT_EQ(l.height, 5 * (135 + 18 + 4) + 4);
    EXPECT_EQ(l.cell_x(6), 4 + 244);
    EXPECT_EQ(l.cell_y(6), 4 + 157);
    // An explicit k, and frames smaller than a thumbnail, which never grow.
    const ContactSheetLayout k = contact_sheet_layout(10, 33, 19, 3);
    EXPECT_EQ(k.thumbnails, 4);
    EXPECT_EQ(k.columns, 2);
    EXPECT_EQ(k.rows, 2);
    EXPECT_EQ(k.thumbnail_width, 33);
    EXPECT_EQ(k.thumbnail_height, 19);
}

// Whether the pixel is the frame's colour (the previews are flat colours) within `tolerance`.
bool has_colour(const std::uint8_t* px, const std::uint8_t* expected, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(px[c] - expected[c]) > tolerance) return false;
    return true;
}

TEST(ContactSheet, EveryKthFrameInTheGridWithItsNumber) {
    ScratchDir dir;
    const std::vector<int> numbers = {0, 1, 2, 4, 5, 7, 8};
    test::write_frames(dir.path().string(), numbers, 33, 19, 24, true);
    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    const ContactSheetLayout l =
        write_contact_sheet(frames, 2, find_label_font(), dir / "sheet.png");
    EXPECT_EQ(l.thumbnails, 4);  // list positions 0, 2, 4, 6: frames 0, 2, 5, 8
    EXPECT_EQ(l.columns, 2);
    EXPECT_EQ(l.rows, 2);

    const test::Pixels sheet = test::read_pixels(dir / "sheet.png");
    ASSERT_EQ(sheet.width, l.width);
    ASSERT_EQ(sheet.height, l.height);
    const std::uint8_t* background = sheet.at(0, 0);
    for (int i = 0; i < l.thumbnails; ++i) {
        const test::Pixels preview = test::read_pixels(frames[2 * i].png);
        const int x = l.cell_x(i), y = l.cell_y(i);
        // The thumbnail is the frame's preview, at its own size here.
        EXPECT_TRUE(has_colour(sheet.at(x + 16, y + 9), preview.at(0, 0), 1)) << i;
        EXPECT_TRUE(has_colour(sheet.at(x, y), preview.at(0, 0), 1)) << i;
        EXPECT_TRUE(has_colour(sheet.at(x + 32, y + 18), preview.at(0, 0), 1)) << i;
        // The label strip below it: background with text, bright pixels that are no frame's.
        int text_pixels = 0;
        for (int yy = y + 19; yy < y + 19 + ContactSheetLayout::kLabelHeight; ++yy)
            for (int xx = x; xx < x + 33; ++xx)
                text_pixels += !has_colour(sheet.at(xx, yy), background, 8);
        EXPECT_GT(text_pixels, 20) << "no frame number drawn under thumbnail " << i;
    }
    // Between cells: background only.
    EXPECT_TRUE(has_colour(sheet.at(l.cell_x(1) - 2, l.cell_y(1) + 5), background, 0));
}

TEST(ContactSheet, DifferentSizesAreAnErrorNamingTheFile) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 1}, 8, 4, 24, true);
    write_png_preview(dir / "frame_0001.png", test::frame_image(1, 6, 4));
    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    EXPECT_EQ(test::error_text(
                  [&] { write_contact_sheet(frames, 1, find_label_font(), dir / "sheet.png"); }),
              dir / "frame_0001.png" +
                  ": is 6x4, the first frame 8x4: the frames of a contact sheet share one size");
    EXPECT_FALSE(std::filesystem::exists(dir / "sheet.png"));
}

TEST(LabelFont, NoneOfTheFontsIsAnErrorNamingThePackage) {
    EXPECT_FALSE(find_label_font().empty());
    EXPECT_EQ(test::error_text([] {
                  find_label_font({"/nonexistent/a.ttf", "/nonexistent/b.ttf"});
              }),
              "no font for the contact sheet's frame numbers: install the Debian package "
              "fonts-dejavu-core (looked for /nonexistent/a.ttf, /nonexistent/b.ttf)");
}

}  // namespace
}  // namespace reel
