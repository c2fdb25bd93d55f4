// The Ctrl-C / SIGTERM handler in process (tests/renderer/cli/processes/interrupt_test.cpp
// interrupts a `reel render` child process).

#include "renderer/batch/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>

namespace reel {
namespace {

TEST(Interrupt, HandlerRecordsTheSignalAndExitCodesFollowTheShell) {
    const std::atomic<int>& flag = install_interrupt_handlers();
    EXPECT_EQ(flag.load(), 0);
    ::raise(SIGTERM);
    EXPECT_EQ(flag.load(), SIGTERM);
    EXPECT_EQ(interrupted_exit_code(SIGINT), 130);
    EXPECT_EQ(interrupted_exit_code(SIGTERM), 143);
    EXPECT_STREQ(signal_name(SIGINT), "SIGINT");
}

}  // namespace
}  // namespace reel
