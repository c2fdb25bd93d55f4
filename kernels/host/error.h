#pragma once
// reel's error values. Library code throws these and never exits; only renderer/cli/main.cpp
// catches, prints one `error: ...` line and returns a non-zero exit code.

#include <stdexcept>
#include <string>
#include <utility>

namespace reel {

// Where in an input file an error was found. Any field may be empty / zero when unknown.
struct FileLoc {
    FileLoc() = default;
    explicit FileLoc(std::string path_, int line_ = 0, int column_ = 0, std::string key_ = {})
        : path(std::move(path_)), line(line_), column(column_), key(std::move(key_)) {}

    std::string path;
    int line = 0;     // 1-based; 0 when unknown
    int column = 0;   // 1-based; 0 when unknown
    std::string key;  // YAML key path such as "image.width", when the file is a job
};

// "job.yaml:3:7: image.width"
inline std::string to_string(const FileLoc& loc) {
    std::string s = loc.path;
    if (loc.line > 0) {
        s += ":" + std::to_string(loc.line);
        if (loc.column > 0) s += ":" + std::to_string(loc.column);
    }
    if (!loc.key.empty()) s += (s.empty() ? "" : ": ") + loc.key;
    return s;
}

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message), detail_(message) {}
    Error(const FileLoc& loc, const std::string& message)
        : std::runtime_error(to_string(loc) + ": " + message), loc_(loc), detail_(message) {}

    // An error about one setting that the thrower knows only by its key, with no file to
    // point into: what() reads "<key> <detail>" ("bvh.bins must be 4..64 (got 2)"), and a
    // reader that knows where the key sits in its file puts that location in front of
    // detail() (renderer/job/job.cpp).
    static Error about_key(const std::string& key, const std::string& detail) {
        return Error(key + " " + detail, FileLoc({}, 0, 0, key), detail);
    }

    const FileLoc& loc() const { return loc_; }
    // What was wrong, without the location in front of it.
    const std::string& detail() const { return detail_; }

  private:
    Error(const std::string& what, FileLoc loc, std::string detail)
        : std::runtime_error(what), loc_(std::move(loc)), detail_(std::move(detail)) {}

    FileLoc loc_;
    std::string detail_;
};

// A broken invariant inside reel: a bug, not bad input.
class InternalError : public Error {
  public:
    using Error::Error;
};

[[noreturn]] inline void throw_internal_error(const char* file, int line, const char* condition) {
    throw InternalError("internal error: check failed at " + std::string(file) + ":" +
                        std::to_string(line) + ": " + condition);
}

}  // namespace reel

// Always on, also in release builds: invariants guard against silently wrong frames.
#define REEL_CHECK(cond)                                                      \
    do {                                                                      \
        if (!(cond)) ::reel::throw_internal_error(__FILE__, __LINE__, #cond); \
    } while (0)
