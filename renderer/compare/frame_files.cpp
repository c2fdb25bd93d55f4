#include "renderer/compare/frame_files.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

#include "kernels/host/error.h"
#include "renderer/job/job.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// `pattern` with `frame` in its %d conversion (the pattern is valid: frame_pattern_error()).
std::string pattern_name(const std::string& pattern, int frame) {
    std::vector<char> text(pattern.size() + 32);
    std::snprintf(text.data(), text.size(), pattern.c_str(), frame);
    return text.data();
}

// `pattern` split around its one %d conversion, %% unescaped: "shot_%04d_v2.exr" ->
// {"shot_", "_v2.exr"}.
struct PatternParts {
    std::string prefix, suffix;
};
PatternParts pattern_parts(const std::string& pattern) {
    PatternParts parts;
    std::string* side = &parts.prefix;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            *side += pattern[i];
        } else if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            *side += '%';
            ++i;
        } else {
            i = pattern.find('d', i);  // flags and width, then the d (validated)
            side = &parts.suffix;
        }
    }
    return parts;
}

// The frame number `name` carries in `pattern`'s %d, if it is a name the pattern writes.
bool frame_number_in_pattern(const std::string& name, const std::string& pattern,
                             const PatternParts& parts, int& frame) {
    if (name.size() <= parts.prefix.size() + parts.suffix.size() ||
        name.compare(0, parts.prefix.size(), parts.prefix) != 0 ||
        name.compare(name.size() - parts.suffix.size(), parts.suffix.size(), parts.suffix) != 0)
        return false;
    const std::string middle =
        name.substr(parts.prefix.size(), name.size() - parts.prefix.size() - parts.suffix.size());
    const std::size_t digits = middle[0] == '-' ? 1 : 0;
    if (middle.size() == digits || middle.size() - digits > 9 ||
        middle.find_first_not_of("0123456789", digits) != std::string::npos)
        return false;
    frame = std::stoi(middle);
    return pattern_name(pattern, frame) == name;  // "%04d" writes 0012, not 012
}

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
    PatternParts parts;
    if (!pattern.empty()) {
        const std::string problem = frame_pattern_error(pattern);
        if (!problem.empty()) throw Error("frame pattern " + problem);
        parts = pattern_parts(pattern);
    }
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder");
    FrameFiles frames;
    fs::directory_iterator it(dir, ec);
    if (ec) throw Error(dir + ": cannot list the folder: " + ec.message());
    for (const fs::directory_entry& entry : it) {
        const std::string name = entry.path().filename().string();
        int frame = 0;
        if (!entry.is_regular_file(ec)) continue;
        const bool is_frame = pattern.empty()
                                  ? frame_number_of(name, frame)
                                  : frame_number_in_pattern(name, pattern, parts, frame);
        if (!is_frame) continue;
        const auto [at, inserted] = frames.emplace(frame, entry.path().string());
        if (!inserted)
            throw Error(dir + ": " + fs::path(at->second).filename().string() + " and " + name +
                        " are both frame " + std::to_string(frame) +
                        "; give the frame pattern (--pattern) to pick one sequence");
    }
    if (frames.empty())
        throw Error(
            dir + ": no EXR frames in the folder" +
            (pattern.empty() ? std::string(" (no *NNNN.exr files)") : " named like " + pattern));
    return frames;
}

}  // namespace reel
