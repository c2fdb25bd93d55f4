#pragma once
// The contact sheet: every k-th frame's preview as a thumbnail in a grid, each with its frame
// number burnt in below it, in one PNG; a render at a glance. Drawn with OpenImageIO
// (ImageBufAlgo resize, paste and render_text) from the PNG previews.

#include <string>
#include <vector>

#include "renderer/preview/frame_files.h"

namespace reel {

// At most this many thumbnails when k is chosen for the user.
inline constexpr int kContactSheetMaxThumbnails = 24;

// Where everything sits on the sheet, in pixels. Cells are a thumbnail with a label strip
// below it; kGap pixels of background surround every cell.
struct ContactSheetLayout {
    static constexpr int kMaxThumbnailWidth = 240;  // thumbnails never grow past the frame
    static constexpr int kLabelHeight = 18;         // the strip holding "frame N"
    static constexpr int kGap = 4;

    int every = 1;  // k: the sheet shows frames at list positions 0, k, 2k, ...
    int thumbnails = 0;
    int columns = 0, rows = 0;  // columns = ceil(sqrt(thumbnails)), rows as many as needed
    int thumbnail_width = 0, thumbnail_height = 0;
    int width = 0, height = 0;  // of the whole sheet

    // The top-left corner of thumbnail `i` (row-major).
    int cell_x(int i) const;
    int cell_y(int i) const;
};

// The smallest k that keeps `frame_count` frames to kContactSheetMaxThumbnails thumbnails.
int default_contact_sheet_every(int frame_count);

// The layout for `frame_count` frames of width x height pixels, every `every`-th (0: the
// default k).
ContactSheetLayout contact_sheet_layout(int frame_count, int width, int height, int every);

// Draws the sheet of `frames` (their PNG previews must exist and share one size) into `path`
// through a temporary name, with the frame numbers in `font` (label_font.h). Throws Error naming
// the file that cannot be read or has another size. Returns the layout drawn.
ContactSheetLayout write_contact_sheet(const std::vector<FrameFile>& frames, int every,
                                       const std::string& font, const std::string& path);

}  // namespace reel
