#pragma once
// Runs the `reel` binary (REEL_BINARY) as a child process with stdout and stderr sent to files,
// as a farm's scheduler would run it.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "kernels/host/error.h"

extern char** environ;

namespace reel::test {

class ReelProcess {
  public:
    // Starts `reel args...`; stdin is /dev/null.
    ReelProcess(const std::vector<std::string>& args, const std::string& stdout_path,
                const std::string& stderr_path) {
        std::vector<std::string> words = {REEL_BINARY};
        words.insert(words.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& w : words) argv.push_back(w.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = posix_spawn(&pid_, REEL_BINARY, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (err != 0) throw Error("posix_spawn(" + std::string(REEL_BINARY) + ") failed");
    }
    ~ReelProcess() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }
    ReelProcess(const ReelProcess&) = delete;
    ReelProcess& operator=(const ReelProcess&) = delete;

    void signal(int signal_number) const { ::kill(pid_, signal_number); }

    // The exit code, or 1000 + the signal that killed the process.
    int wait() {
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
    }

  private:
    pid_t pid_ = -1;
};

// Runs `reel args...` to the end and returns its exit code.
inline int run_reel(const std::vector<std::string>& args, const std::string& stdout_path,
                    const std::string& stderr_path) {
    return ReelProcess(args, stdout_path, stderr_path).wait();
}

}  // namespace reel::test
