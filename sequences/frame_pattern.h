#pragma once
// The file name pattern of a per-frame sequence: a printf conversion (`seq/frame_%04d.obj`) or
// a run of '#' (`seq/frame_####.obj`, the same as %04d), expanded with a file index. Only the
// file name may hold the frame number; the folder is fixed, so a sequence can be listed with
// one directory scan.

#include <string>
#include <vector>

namespace reel {

class FramePattern {
  public:
    // Parses `pattern`: exactly one frame-number field in the file name part, either %d, %Nd,
    // %0Nd (N <= 9) or a run of 1..9 '#'; "%%" is a literal '%'. Anything else (no field, two
    // fields, %s or %x, a field in the folder part, a '#' run next to a %d) is a reel::Error
    // naming the pattern.
    static FramePattern parse(const std::string& pattern);

    // Whether `spec` looks like a frame pattern at all (has a '%' or a '#' in its file name),
    // which is how open_sequence() tells a sequence from a single file.
    static bool looks_like_pattern(const std::string& spec);

    const std::string& pattern() const { return pattern_; }

    // The path of file `index` (>= 0): the field zero-padded to its width, wider when needed,
    // as printf does ("frame_%04d.obj", 12345 -> "frame_12345.obj").
    std::string path(long long index) const;

    // The indices of the files in the pattern's folder whose names the pattern produces
    // exactly (so "frame_7.obj" does not match %04d), ascending. A missing folder gives none.
    std::vector<long long> scan() const;

  private:
    std::string pattern_;
    std::string folder_;           // with a trailing separator, or "" for the current folder
    std::string prefix_, suffix_;  // file name around the field, %% already unescaped
    int width_ = 0;                // zero-padded minimum width; 0 for a plain %d
};

}  // namespace reel
