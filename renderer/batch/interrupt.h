#pragma once
// Ctrl-C and SIGTERM for `reel render`: the first signal asks the frame loop to stop after the
// frame in flight (FrameLoopOptions::stop), so that every frame on disk is whole, the CSV is
// flushed and the user is told how to resume; a second signal of the same kind kills the process
// at once (the default action), for a user who does not want to wait for a slow frame. Even
// then no partial frame appears under a frame's name: frames are written to
// <name>.tmp-<host>-<pid> and renamed (exr_writer.h), and only such a temporary file can
// remain, which `--resume` removes (stale_temporaries.h).

#include <atomic>

namespace reel {

// Installs the handlers for SIGINT and SIGTERM and returns the flag they set: 0 until a signal
// arrives, then its number. Call once, from main's thread, before rendering.
const std::atomic<int>& install_interrupt_handlers();

// 128 + signal, the shell's convention for a process ended by a signal (130 for SIGINT, 143 for
// SIGTERM): the exit code of an interrupted render.
int interrupted_exit_code(int signal_number);

// "SIGINT", "SIGTERM", or "a signal".
const char* signal_name(int signal_number);

}  // namespace reel
