#pragma once
// Frame files: OpenEXR (RGBA, half or float, ZIP) with reel's header attributes, and an optional
// 8-bit sRGB PNG preview. Both are written to a temporary name in the destination folder and
// renamed into place, so a frame on disk is always complete: a crash or a full disk leaves
// either the previous state or a whole file, never a truncated one.

#include <string>
#include <variant>
#include <vector>

#include "renderer/tracer.h"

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
// OpenImageIO fails; the temporary file is removed in every case.
void write_exr(const std::string& path, const Image& image,
               const std::vector<ExrAttribute>& attributes, const ExrWriteOptions& options);

// The PNG preview: linear RGB encoded with the sRGB transfer curve, clamped to [0, 1], 8 bits
// per channel, no alpha. Always replaces an existing preview (it is derived from the EXR).
void write_png_preview(const std::string& path, const Image& image);

// The sRGB encoding of one linear value in [0, 1] (IEC 61966-2-1).
float linear_to_srgb(float linear);

// The temporary name a file is written under before the rename: "<path>.tmp-<host>-<pid>", in
// the same folder so that the rename never crosses file systems, and naming its writer so that
// `--resume` can tell a killed render's leftovers from a live one's (stale_temporaries.h).
std::string temporary_path(const std::string& path);

}  // namespace reel
