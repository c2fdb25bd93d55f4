#include "renderer/job/frame_files.h"

#include <filesystem>

#include "sequences/frame_pattern.h"

namespace reel {

FrameFiles frames_named(const std::string& dir, const std::string& pattern) {
    const FramePattern names = FramePattern::parse((std::filesystem::path(dir) / pattern).string());
    FrameFiles frames;
    for (const long long f : names.scan()) frames.emplace(static_cast<int>(f), names.path(f));
    return frames;
}

}  // namespace reel
