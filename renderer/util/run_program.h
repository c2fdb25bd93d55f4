#pragma once
// External programs that reel runs as child processes: gnuplot for plots (plot.h) and ffmpeg
// for movies (renderer/preview). Each is looked up on PATH and started with posix_spawn and an
// argument vector, never through a shell, so file names need no quoting; stdin is /dev/null,
// and stdout and stderr are captured together, to be shown when the program fails. A program
// that is not installed is one Error naming the Debian package that provides it.

#include <string>
#include <vector>

namespace reel {

// A program reel runs, and the Debian package that installs it (named when it is missing).
struct ExternalProgram {
    const char* name;            // looked up on PATH, e.g. "ffmpeg"
    const char* debian_package;  // e.g. "ffmpeg"
};

// The path of the executable `name` in the first folder of PATH that has one (the C library's
// default search path when PATH is unset), or "" when there is none.
std::string find_program(const std::string& name);

// find_program(program.name), or an Error when it is missing:
// "ffmpeg not found on PATH: install the Debian package ffmpeg".
std::string require_program(const ExternalProgram& program);

struct ProgramRun {
    int exit_code = 0;   // the program's exit status; 128 + the signal when a signal ended it
    std::string output;  // stdout and stderr, interleaved as written
};

// Runs `program` with `args` (what follows argv[0]) in `working_dir` ("" for this process's
// folder) and waits for it. Throws Error when the program is missing or cannot be started, or
// when its output cannot be read or its exit status learnt (waitpid fails, as it does with
// ECHILD when SIGCHLD is ignored); a program that runs and fails is reported in the result.
ProgramRun run_program(const ExternalProgram& program, const std::vector<std::string>& args,
                       const std::string& working_dir = "");

// The last `max_lines` non-empty lines of a program's output joined by " | ", so that a
// failure still fits the one `error: ...` line the CLI prints; "no output" when there is none.
std::string output_tail(const std::string& output, int max_lines = 4);

}  // namespace reel
