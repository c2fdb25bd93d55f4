#include "renderer/compare/frame_files.h"

#include <cctype>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/job/frame_files.h"
#include "renderer/job/job.h"
#include "sequences/frame_pattern.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

bool ends_with_exr(const std::string& name) {
    if (name.size() < 4) return false;
    std::string ext = name.substr(name.size() - 4);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".exr";
}

}  // namespace

bool frame_number_of(const std::string& file_name, int& frame) {
    if (file_name.size() <= 4 || !ends_with_exr(file_name)) return false;
    const std::size_t end = file_name.size() - 4;
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(file_name[begin - 1]))) --begin;
    // Nine digits at most: a frame number fits an int.
    if (begin == end || end - begin > 9) return false;
    frame = std::stoi(file_name.substr(begin, end - begin));
    // A '-' counts as a sign only after a separator, as %d writes it ("shot.-3.exr"), not in
    // "take-12.exr".
    if (begin >= 2 && file_name[begin - 1] == '-' &&
        !std::isalnum(static_cast<unsigned char>(file_name[begin - 2])))
        frame = -frame;
    return true;
}

FrameFiles frames_in_folder(const std::string& dir, const std::string& pattern) {
    if (!pattern.empty()) {
        const std::string problem = frame_pattern_error(pattern);
        if (!problem.empty()) throw Error("frame pattern " + problem);
    }
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder");
    FrameFiles frames;
    if (!pattern.empty()) {
        // Exactly the names the pattern writes, as `reel preview` finds them.
        frames = frames_named(dir, pattern);
    } else {
        fs::directory_iterator it(dir, ec);
        if (ec) throw Error(dir + ": cannot list the folder: " + ec.message());
        for (const fs::directory_entry& entry : it) {
            const std::string name = entry.path().filename().string();
            int frame = 0;
            if (!entry.is_regular_file(ec) || !frame_number_of(name, frame)) continue;
            const auto [at, inserted] = frames.emplace(frame, entry.path().string());
            if (!inserted)
                throw Error(dir + ": " + fs::path(at->second).filename().string() + " and " + name +
                            " are both frame " + std::to_string(frame) +
                            "; give the frame pattern (--pattern) to pick one sequence");
        }
    }
    if (frames.empty())
        throw Error(
            dir + ": no EXR frames in the folder" +
            (pattern.empty() ? std::string(" (no *NNNN.exr files)") : " named like " + pattern));
    return frames;
}

}  // namespace reel
