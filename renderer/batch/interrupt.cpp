#include "renderer/batch/interrupt.h"

#include <signal.h>

#include <cstring>

#include "kernels/host/error.h"

namespace reel {
namespace {

// The one piece of global mutable state in reel. A signal handler cannot be handed an object:
// it sees only the signal number, so whatever it reports must live at namespace scope. It is
// kept to the minimum a handler may touch (async-signal-safe: a lock-free atomic, written only
// by the handler and read by the frame loop through the reference that
// install_interrupt_handlers() returns); everything else reaches the frame loop as a parameter.
std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler needs a lock-free atomic");

extern "C" void on_interrupt(int signal_number) {
    int expected = 0;
    if (!g_interrupt_signal.compare_exchange_strong(expected, signal_number)) {
        // The second signal: the default action (terminate), now. Both calls are
        // async-signal-safe.
        ::signal(signal_number, SIG_DFL);
        ::raise(signal_number);
    }
}

}  // namespace

const std::atomic<int>& install_interrupt_handlers() {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: system calls in the OpenCL runtime's threads, which may receive the signal,
    // resume instead of failing with EINTR.
    action.sa_flags = SA_RESTART;
    for (const int s : {SIGINT, SIGTERM})
        if (::sigaction(s, &action, nullptr) != 0)
            throw Error(std::string("cannot install the handler for ") + signal_name(s) + ": " +
                        std::strerror(errno));
    return g_interrupt_signal;
}

int interrupted_exit_code(int signal_number) { return 128 + signal_number; }

const char* signal_name(int signal_number) {
    switch (signal_number) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "a signal";
    }
}

}  // namespace reel
