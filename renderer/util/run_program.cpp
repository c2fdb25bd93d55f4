#include "renderer/util/run_program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "kernels/host/error.h"

extern char** environ;

namespace reel {
namespace {

// PATH as execvp() reads it: unset means the C library's default search path.
std::string search_path() {
    if (const char* path = std::getenv("PATH")) return path;
    const std::size_t size = ::confstr(_CS_PATH, nullptr, 0);
    std::string path(size, '\0');
    if (size > 0) ::confstr(_CS_PATH, path.data(), size);
    return path.c_str();
}

bool is_executable_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           ::access(path.c_str(), X_OK) == 0;
}

// Closes a file descriptor on every way out of run_program().
class Descriptor {
  public:
    explicit Descriptor(int fd = -1) : fd_(fd) {}
    ~Descriptor() { reset(); }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    void reset() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

  private:
    int fd_;
};

class SpawnActions {
  public:
    SpawnActions() { posix_spawn_file_actions_init(&actions_); }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
    posix_spawn_file_actions_t* get() { return &actions_; }

  private:
    posix_spawn_file_actions_t actions_;
};

}  // namespace

std::string find_program(const std::string& name) {
    if (name.empty()) return "";
    if (name.find('/') != std::string::npos) return is_executable_file(name) ? name : "";
    std::stringstream folders(search_path());
    for (std::string folder; std::getline(folders, folder, ':');) {
        // An empty entry is the current folder, as for execvp().
        const std::string candidate = (folder.empty() ? "." : folder) + "/" + name;
        if (is_executable_file(candidate)) return candidate;
    }
    return "";
}

std::string require_program(const ExternalProgram& program) {
    const std::string path = find_program(program.name);
    if (path.empty())
        throw Error(std::string(program.name) + " not found on PATH: install the Debian package " +
                    program.debian_package);
    return path;
}

ProgramRun run_program(const ExternalProgram& program, const std::vector<std::string>& args,
                       const std::string& working_dir) {
    const std::string path = require_program(program);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw Error(std::string("cannot run ") + program.name + ": pipe: " + std::strerror(errno));
    Descriptor read_end(fds[0]), write_end(fds[1]);

    SpawnActions actions;
    posix_spawn_file_actions_addopen(actions.get(), 0, "/dev/null", O_RDONLY, 0);
    // dup2 clears close-on-exec on the copies, so the child keeps exactly stdout and stderr.
    posix_spawn_file_actions_adddup2(actions.get(), write_end.get(), 1);
    posix_spawn_file_actions_adddup2(actions.get(), write_end.get(), 2);
    if (!working_dir.empty())
        posix_spawn_file_actions_addchdir_np(actions.get(), working_dir.c_str());

    std::vector<std::string> words = {program.name};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);

    pid_t pid = -1;
    const int err = ::posix_spawn(&pid, path.c_str(), actions.get(), nullptr, argv.data(), environ);
    if (err != 0)
        throw Error(std::string("cannot start ") + program.name + " (" + path +
                    "): " + std::strerror(err));
    write_end.reset();  // else the read below never sees the end of the output

    ProgramRun run;
    char buf[4096];
    int read_error = 0;
    while (true) {
        const ssize_t n = ::read(read_end.get(), buf, sizeof buf);
        if (n > 0) {
            run.output.append(buf, static_cast<std::size_t>(n));
        } else if (n == 0) {
            break;
        } else if (errno != EINTR) {
            read_error = errno;
            break;
        }
    }
    // Reaped even after a read error, so no zombie is left; neither failure may pass for the
    // program's own success, since its status is then unknown.
    int status = 0;
    int wait_error = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno == EINTR) continue;
        wait_error = errno;
        break;
    }
    if (read_error != 0)
        throw Error(std::string("cannot read the output of ") + program.name + ": " +
                    std::strerror(read_error));
    if (wait_error != 0)
        throw Error(std::string("cannot learn how ") + program.name +
                    " ended: waitpid: " + std::strerror(wait_error) +
                    (wait_error == ECHILD ? " (is SIGCHLD ignored?)" : ""));
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return run;
}

std::string output_tail(const std::string& output, int max_lines) {
    std::vector<std::string> lines;
    std::stringstream in(output);
    for (std::string line; std::getline(in, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (!line.empty()) lines.push_back(line);
    }
    if (lines.empty()) return "no output";
    std::string tail;
    const std::size_t first =
        lines.size() > static_cast<std::size_t>(max_lines) ? lines.size() - max_lines : 0;
    for (std::size_t i = first; i < lines.size(); ++i)
        tail += (tail.empty() ? "" : " | ") + lines[i];
    return tail;
}

}  // namespace reel
