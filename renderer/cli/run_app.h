#pragma once
// The one catch of every reel executable: parses and runs `app`; an error becomes a single
// `error: ...` line on stderr and exit code 1, a usage error CLI11's message and exit code 2.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

namespace reel {

inline int run_app(CLI::App& app, int argc, char** argv, const int& exit_code) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version print and succeed; a usage error prints CLI11's message.
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return exit_code;
}

}  // namespace reel
