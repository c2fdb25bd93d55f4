#pragma once
// The one catch of every reel executable: parses and runs `app`; an error becomes a single
// `error: ...` line on stderr and exit code 1 (an ExitCodeError's own code), a usage error
// CLI11's message and exit code 2.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

namespace reel {

// An error after the command's main work is done and kept, which therefore exits with a code of
// its own: `reel render` exits 3 when the movie step fails after every frame and stats.csv are
// on disk, so that a farm does not render the frames again. Printed like any other error.
class ExitCodeError : public std::runtime_error {
  public:
    ExitCodeError(int exit_code, const std::string& message)
        : std::runtime_error(message), exit_code_(exit_code) {}
    int exit_code() const { return exit_code_; }

  private:
    int exit_code_;
};

inline int run_app(CLI::App& app, int argc, char** argv, const int& exit_code) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version print and succeed; a usage error prints CLI11's message.
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const ExitCodeError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return e.exit_code();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return exit_code;
}

}  // namespace reel
