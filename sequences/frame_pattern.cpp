#include "sequences/frame_pattern.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// 9 digits keep every index an int-sized frame number (the job's frames are <= 9999999).
constexpr int kMaxWidth = 9;

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

[[noreturn]] void bad(const std::string& pattern, const std::string& why) {
    throw Error(FileLoc{pattern}, "bad frame pattern: " + why +
                                      " (expected one %d, %04d or #### field in the file name, "
                                      "e.g. seq/frame_%04d.obj)");
}

}  // namespace

bool FramePattern::looks_like_pattern(const std::string& spec) {
    const std::string name = fs::path(spec).filename().string();
    return name.find_first_of("%#") != std::string::npos;
}

FramePattern FramePattern::parse(const std::string& pattern) {
    FramePattern p;
    p.pattern_ = pattern;
    const fs::path path(pattern);
    const std::string name = path.filename().string();
    const std::string folder = path.parent_path().string();
    if (folder.find_first_of("%#") != std::string::npos)
        bad(pattern, "the folder '" + folder + "' holds a '%' or '#'; only the file name may");
    if (name.empty()) bad(pattern, "no file name");
    p.folder_ = folder.empty() ? "" : (path.parent_path() / "").string();

    bool found = false;
    std::string* out = &p.prefix_;
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        if (c == '%') {
            if (i + 1 < name.size() && name[i + 1] == '%') {
                *out += '%';
                ++i;
                continue;
            }
            std::size_t j = i + 1;
            const bool zero = j < name.size() && name[j] == '0';
            if (zero) ++j;
            const std::size_t digits_start = j;
            while (j < name.size() && is_digit(name[j])) ++j;
            if (j >= name.size() || name[j] != 'd')
                bad(pattern, "'" + name.substr(i, j + 1 - i) +
                                 "' is not a %d conversion (only %d, %Nd and %0Nd are allowed)");
            const std::string digits = name.substr(digits_start, j - digits_start);
            const int width = digits.empty() ? 0 : std::stoi(digits.substr(0, 3));
            if (width > kMaxWidth || digits.size() > 3)
                bad(pattern,
                    "field width " + digits + " is wider than " + std::to_string(kMaxWidth));
            // %5d pads with spaces; nobody names files that way, so it is refused, not guessed.
            if (width > 0 && !zero)
                bad(pattern,
                    "'" + name.substr(i, j + 1 - i) + "' pads with spaces; use %0" + digits + "d");
            if (found) bad(pattern, "more than one frame-number field");
            found = true;
            p.width_ = width;
            out = &p.suffix_;
            i = j;
        } else if (c == '#') {
            std::size_t j = i;
            while (j < name.size() && name[j] == '#') ++j;
            const std::size_t run = j - i;
            if (run > static_cast<std::size_t>(kMaxWidth))
                bad(pattern, "a run of " + std::to_string(run) + " '#' is longer than " +
                                 std::to_string(kMaxWidth));
            if (found) bad(pattern, "more than one frame-number field");
            found = true;
            p.width_ = static_cast<int>(run);
            out = &p.suffix_;
            i = j - 1;
        } else {
            *out += c;
        }
    }
    if (!found) bad(pattern, "no frame-number field");
    // "f_%d1.obj": the digits after the field would run into the number's own digits.
    if (!p.suffix_.empty() && is_digit(p.suffix_.front()))
        bad(pattern, "a digit follows the frame-number field");
    return p;
}

std::string FramePattern::path(long long index) const {
    std::string digits = std::to_string(index);
    if (static_cast<int>(digits.size()) < width_)
        digits.insert(0, static_cast<std::size_t>(width_) - digits.size(), '0');
    return folder_ + prefix_ + digits + suffix_;
}

std::vector<long long> FramePattern::scan() const {
    std::vector<long long> indices;
    std::error_code ec;
    const fs::path folder = folder_.empty() ? fs::path(".") : fs::path(folder_);
    fs::directory_iterator it(folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix_.size() + suffix_.size()) continue;
        if (name.compare(0, prefix_.size(), prefix_) != 0) continue;
        if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) continue;
        const std::string digits =
            name.substr(prefix_.size(), name.size() - prefix_.size() - suffix_.size());
        if (digits.size() > static_cast<std::size_t>(kMaxWidth) ||
            !std::all_of(digits.begin(), digits.end(), is_digit))
            continue;
        const long long index = std::stoll(digits);
        // Only names the pattern itself would write: "frame_07.obj" is no file of %04d.
        if (fs::path(path(index)).filename().string() != name) continue;
        if (!it->is_regular_file(ec)) continue;
        indices.push_back(index);
    }
    std::sort(indices.begin(), indices.end());
    return indices;
}

}  // namespace reel
