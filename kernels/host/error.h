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
    int line = 0;    // 1-based; 0 when unknown
    int column = 0;  // 1-based; 0 when unknown
    std::string key; // YAML key path such as "image.width", when the file is a job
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
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    Error(const FileLoc& loc, const std::string& message)
        : std::runtime_error(to_string(loc) + ": " + message), loc_(loc) {}
    const FileLoc& loc() const { return loc_; }

  private:
    FileLoc loc_;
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
#define REEL_CHECK(cond)                                                            \
    do {                                                                            \
        if (!(cond)) ::reel::throw_internal_error(__FILE__, __LINE__, #cond);       \
    } while (0)
