#include "renderer/util/run_program.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "tests/support/error_text.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

const ExternalProgram kShell{"sh", "dash"};

TEST(FindProgram, FindsAnExecutableOnPath) {
    const std::string sh = find_program("sh");
    EXPECT_FALSE(sh.empty());
    EXPECT_EQ(sh.back(), 'h');
    EXPECT_EQ(find_program("reel-no-such-program"), "");
}

TEST(FindProgram, PathOfAnEmptyFolderFindsNothing) {
    const test::ScratchDir dir("empty_path");
    const test::ScopedEnv path("PATH", dir.path().string());
    EXPECT_EQ(find_program("sh"), "");
    EXPECT_EQ(test::error_text([] {
                  require_program(ExternalProgram{"gnuplot", "gnuplot-nox"});
              }),
              "gnuplot not found on PATH: install the Debian package gnuplot-nox");
}

TEST(RunProgram, MissingProgramIsAnErrorNamingItsPackage) {
    const std::string e = test::error_text([] {
        run_program(ExternalProgram{"reel-no-such-program", "reel-tools"}, {});
    });
    EXPECT_EQ(e, "reel-no-such-program not found on PATH: install the Debian package reel-tools");
}

TEST(RunProgram, CapturesStdoutStderrAndTheExitCode) {
    const ProgramRun run = run_program(kShell, {"-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(run.exit_code, 3);
    EXPECT_EQ(run.output, "out\nerr\n");
}

TEST(RunProgram, ArgumentsReachTheProgramUnparsed) {
    // No shell in between: spaces, quotes and $ arrive as written.
    const ProgramRun run = run_program(kShell, {"-c", "printf '%s' \"$0\"", "a b'c $HOME"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_EQ(run.output, "a b'c $HOME");
}

TEST(RunProgram, RunsInTheWorkingFolder) {
    const test::ScratchDir dir;
    const ProgramRun run = run_program(kShell, {"-c", "pwd -P"}, dir.path().string());
    EXPECT_EQ(run.output, std::filesystem::canonical(dir.path()).string() + "\n");
}

TEST(RunProgram, StdinIsEmpty) {
    const ProgramRun run = run_program(kShell, {"-c", "cat; echo done"});
    EXPECT_EQ(run.output, "done\n");
}

// With SIGCHLD ignored the kernel reaps children itself and waitpid() fails with ECHILD: the
// exit status is lost, which must be an error, not a success.
TEST(RunProgram, AnUnknownExitStatusIsAnError) {
    struct sigaction ignore {
    }, previous{};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ASSERT_EQ(sigaction(SIGCHLD, &ignore, &previous), 0);
    const std::string e = test::error_text([] { run_program(kShell, {"-c", "exit 0"}); });
    sigaction(SIGCHLD, &previous, nullptr);
    EXPECT_NE(e.find("cannot learn how sh ended: waitpid: No child processes"), std::string::npos)
        << e;
    // And with the handler back, the same run succeeds.
    EXPECT_EQ(run_program(kShell, {"-c", "exit 0"}).exit_code, 0);
}

TEST(OutputTail, LastNonEmptyLinesOnOneLine) {
    EXPECT_EQ(output_tail("a\n\nb\r\nc\nd\n", 3), "b | c | d");
    EXPECT_EQ(output_tail("only\n"), "only");
    EXPECT_EQ(output_tail(""), "no output");
}

}  // namespace
}  // namespace reel
