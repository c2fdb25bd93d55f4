#pragma once
// Frame files: OpenEXR (RGBA, half or float, ZIP) with reel's header attributes, and an optional
// 8-bit sRGB PNG preview. Both are written to a temporary name in the destination folder and
// renamed into place, so a frame on disk is always complete: a crash or a full disk leaves
// either the previous state or a whole file, never a truncated one.

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "renderer/util/image.h"
#include "renderer/util/temporary_file.h"

namespace reel {

// One EXR header attribute, e.g. {"reel:frame", 12}. Names in the "reel:" namespace are
// reel's own; see frame_loop.cpp for the set a rendered frame carries.
struct ExrAttribute {
    std::string name;
    std::variant<int, float, std::string> value;
};

struct ExrWriteOptions {
    bool half = true;        // 16-bit half channels; false writes 32-bit float
    bool overwrite = false;  // replace an existing file; else an existing `path` is an Error
};

// Writes `image` (linear RGBA, row 0 at the top) to `path`. Throws Error naming the file when
// the folder is missing or unwritable, when the file exists and !options.overwrite, or when
// OpenImageIO fails; the temporary file is removed in every case. `before_rename`, when set,
// is called once the temporary file is complete, before it is renamed into place (the tests'
// fault points, fault_point.h).
void write_exr(const std::string& path, const Image& image,
               const std::vector<ExrAttribute>& attributes, const ExrWriteOptions& options,
               const std::function<void()>& before_rename = {});

// The PNG preview: linear RGB encoded with the sRGB transfer curve, clamped to [0, 1], 8 bits
// per channel, no alpha. Always replaces an existing preview (it is derived from the EXR).
void write_png_preview(const std::string& path, const Image& image);

// The image as an EXR written with `half` stores it: each value rounded to a 16-bit half when
// `half`, else unchanged. A frame's preview is made from this, so that a preview made again
// from the EXR (`--resume`, `reel preview`) has the same pixels.
Image as_stored_in_exr(const Image& image, bool half);

// Where a frame's preview goes: beside its EXR, with the extension .png.
std::string preview_path(const std::string& exr_path);

// An 8-bit sRGB RGB image (rows from the top, 3 bytes a pixel) as a PNG, through a temporary
// name like the frames; replaces an existing file. The previews, and contact sheets made of
// them (renderer/preview), are written with it.
void write_srgb_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgb);

// The sRGB encoding of one linear value in [0, 1] (IEC 61966-2-1).
float linear_to_srgb(float linear);

}  // namespace reel
