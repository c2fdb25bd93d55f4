#include "renderer/preview/contact_sheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "kernels/host/error.h"
#include "renderer/batch/exr_writer.h"

namespace reel {
namespace {

constexpr float kBackground[] = {0.12f, 0.12f, 0.12f};  // dark grey, so any frame stands out
constexpr float kLabelColor[] = {0.9f, 0.9f, 0.9f};
constexpr int kLabelFontSize = 13;

// A preview read as 8-bit RGB; throws Error naming the file.
OIIO::ImageBuf read_preview(const std::string& path) {
    OIIO::ImageBuf image(path);
    if (!image.read(0, 0, 0, 3, true, OIIO::TypeDesc::UINT8))
        throw Error(FileLoc{path}, "cannot read the preview: " + image.geterror());
    if (image.nchannels() < 3) throw Error(FileLoc{path}, "the preview is not an RGB image");
    return image;
}

}  // namespace

int ContactSheetLayout::cell_x(int i) const {
    return kGap + (i % columns) * (thumbnail_width + kGap);
}

int ContactSheetLayout::cell_y(int i) const {
    return kGap + (i / columns) * (thumbnail_height + kLabelHeight + kGap);
}

int default_contact_sheet_every(int frame_count) {
    return std::max(1, (frame_count + kContactSheetMaxThumbnails - 1) / kContactSheetMaxThumbnails);
}

ContactSheetLayout contact_sheet_layout(int frame_count, int width, int height, int every) {
    REEL_CHECK(frame_count > 0 && width > 0 && height > 0 && every >= 0);
    ContactSheetLayout l;
    l.every = every > 0 ? every : default_contact_sheet_every(frame_count);
    l.thumbnails = (frame_count + l.every - 1) / l.every;
    l.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(l.thumbnails))));
    l.rows = (l.thumbnails + l.columns - 1) / l.columns;
    l.thumbnail_width = std::min(width, ContactSheetLayout::kMaxThumbnailWidth);
    l.thumbnail_height = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(height) * l.thumbnail_width / width)));
    l.width = l.columns * (l.thumbnail_width + ContactSheetLayout::kGap) + ContactSheetLayout::kGap;
    l.height = l.rows * (l.thumbnail_height + ContactSheetLayout::kLabelHeight +
                         ContactSheetLayout::kGap) +
               ContactSheetLayout::kGap;
    return l;
}

ContactSheetLayout write_contact_sheet(const std::vector<FrameFile>& frames, int every,
                                       const std::string& font, const std::string& path) {
    REEL_CHECK(!frames.empty());
    const OIIO::ImageBuf first = read_preview(frames.front().png);
    const int width = first.spec().width, height = first.spec().height;
    const ContactSheetLayout layout =
        contact_sheet_layout(static_cast<int>(frames.size()), width, height, every);

    OIIO::ImageBuf sheet(OIIO::ImageSpec(layout.width, layout.height, 3, OIIO::TypeDesc::UINT8));
    OIIO::ImageBufAlgo::fill(sheet, kBackground);
    for (int i = 0; i < layout.thumbnails; ++i) {
        const FrameFile& frame = frames[static_cast<std::size_t>(i) * layout.every];
        const OIIO::ImageBuf preview = i == 0 ? first : read_preview(frame.png);
        if (preview.spec().width != width || preview.spec().height != height)
            throw Error(FileLoc{frame.png}, "is " + std::to_string(preview.spec().width) + "x" +
                                                std::to_string(preview.spec().height) +
                                                ", the first frame " + std::to_string(width) + "x" +
                                                std::to_string(height) +
                                                ": the frames of a contact sheet share one size");
        const OIIO::ImageBuf thumbnail =
            layout.thumbnail_width == width
                ? preview
                : OIIO::ImageBufAlgo::resize(
                      preview, "", 0.0f,
                      OIIO::ROI(0, layout.thumbnail_width, 0, layout.thumbnail_height, 0, 1, 0, 3));
        const int x = layout.cell_x(i), y = layout.cell_y(i);
        if (!OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, thumbnail))
            throw Error(FileLoc{path}, "cannot paste " + frame.png + ": " + sheet.geterror());
        // The label is clipped to its cell, so a long number never runs into the next one.
        const OIIO::ROI cell(x, x + layout.thumbnail_width, y,
                             y + layout.thumbnail_height + ContactSheetLayout::kLabelHeight);
        if (!OIIO::ImageBufAlgo::render_text(
                sheet, x + 2, y + layout.thumbnail_height + ContactSheetLayout::kLabelHeight - 4,
                "frame " + std::to_string(frame.frame), kLabelFontSize, font, kLabelColor,
                OIIO::ImageBufAlgo::TextAlignX::Left, OIIO::ImageBufAlgo::TextAlignY::Baseline, 0,
                cell))
            throw Error(FileLoc{path}, "cannot draw the frame numbers with the font " + font +
                                           ": " + sheet.geterror());
    }
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(layout.width) * layout.height * 3);
    if (!sheet.get_pixels(OIIO::ROI(0, layout.width, 0, layout.height, 0, 1, 0, 3),
                          OIIO::TypeDesc::UINT8, rgb.data()))
        throw InternalError("internal error: contact sheet pixels: " + sheet.geterror());
    write_srgb_png(path, layout.width, layout.height, rgb);
    return layout;
}

}  // namespace reel
