#pragma once
// Runs the `reel` binary (REEL_BINARY) as a child process with stdout and stderr sent to files,
// as a farm's scheduler would run it.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

#include "kernels/host/error.h"

extern char** environ;

namespace reel::test {

class ReelProcess {
  public:
    // Starts `reel args...`; stdin is /dev/null. With a `wrapper` (a command and its words,
    // e.g. {"unshare", "--uts", ...}), that command is started, found on PATH, with REEL_BINARY
    // and `args` after its words.
    ReelProcess(const std::vector<std::string>& args, const std::string& stdout_path,
                const std::string& stderr_path, const std::vector<std::string>& wrapper = {}) {
        std::vector<std::string> words = wrapper;
        words.push_back(REEL_BINARY);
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
        const int err =
            posix_spawnp(&pid_, words[0].c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (err != 0) throw Error("posix_spawn(" + words[0] + ") failed");
    }
    ~ReelProcess() {
        if (pid_ > 0 && !ended_) {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }
    ReelProcess(const ReelProcess&) = delete;
    ReelProcess& operator=(const ReelProcess&) = delete;

    void signal(int signal_number) const { ::kill(pid_, signal_number); }

    pid_t pid() const { return pid_; }

    // The exit code, or 1000 + the signal that killed the process.
    int wait() {
        if (!ended_) {
            int status = 0;
            while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
            }
            end(status);
        }
        pid_ = -1;
        return code_;
    }

    // Whether the process has ended, without waiting.
    bool ended() {
        int status = 0;
        if (!ended_ && pid_ > 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) end(status);
        return ended_;
    }

    // Waits until the process stops (SIGSTOP) or ends; true when it stopped.
    bool wait_until_stopped() {
        int status = 0;
        while (::waitpid(pid_, &status, WUNTRACED) < 0 && errno == EINTR) {
        }
        if (WIFSTOPPED(status)) return true;
        end(status);
        return false;
    }

  private:
    void end(int status) {
        ended_ = true;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
    }

    pid_t pid_ = -1;
    bool ended_ = false;
    int code_ = -1;
};

// Runs `reel args...` to the end and returns its exit code.
inline int run_reel(const std::vector<std::string>& args, const std::string& stdout_path,
                    const std::string& stderr_path) {
    return ReelProcess(args, stdout_path, stderr_path).wait();
}

}  // namespace reel::test
