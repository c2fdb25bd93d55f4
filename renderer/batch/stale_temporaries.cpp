#include "renderer/batch/stale_temporaries.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include "renderer/batch/file_lock.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// Whether process `pid` exists on this machine. EPERM means it exists under another user.
bool process_exists(long pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

}  // namespace

TemporaryLock::TemporaryLock(const std::string& path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

TemporaryLock::~TemporaryLock() {
    if (fd_ >= 0) ::close(fd_);
}

bool parse_temporary_name(const std::string& path, TemporaryName& name) {
    const std::string marker = ".tmp-";
    const std::size_t at = path.rfind(marker);
    if (at == std::string::npos || at == 0) return false;
    const std::string rest = path.substr(at + marker.size());
    const std::size_t dash = rest.rfind('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == rest.size()) return false;
    const std::string digits = rest.substr(dash + 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        return false;
    name.target = path.substr(0, at);
    name.host = rest.substr(0, dash);
    name.pid = std::strtol(digits.c_str(), nullptr, 10);
    return true;
}

StaleTemporaries remove_stale_temporaries(const std::vector<std::string>& targets) {
    // One listing per folder, however many frames live in it.
    std::map<fs::path, std::set<std::string>> by_folder;
    for (const std::string& t : targets) {
        const fs::path p(t);
        by_folder[p.parent_path()].insert(p.filename().string());
    }
    const std::string host = temporary_host_name();
    StaleTemporaries result;
    std::error_code ec;
    for (const auto& [folder, names] : by_folder) {
        fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec);
        if (ec) continue;  // a folder not made yet holds no temporaries
        for (const fs::directory_entry& entry : it) {
            TemporaryName name;
            const std::string file = entry.path().filename().string();
            if (!parse_temporary_name(file, name) || !names.count(name.target)) continue;
            const std::string path = entry.path().string();
            const std::string writer = "process " + std::to_string(name.pid) + " on " + name.host;
            if (name.host != host) {
                result.kept.push_back(path + ": left alone, written by " + writer +
                                      ", which this machine cannot see");
                result.other_hosts.emplace((folder / name.target).string(), path);
            } else if (process_exists(name.pid)) {
                result.kept.push_back(path + ": left alone, " + writer + " is still running");
            } else if (lock_is_held(path)) {
                result.kept.push_back(path + ": left alone, a live writer holds it (" + writer +
                                      " in another PID namespace?)");
            } else if (fs::remove(path, ec); !ec) {
                result.removed.push_back(path + ": removed, " + writer + " is gone");
            } else {
                result.kept.push_back(path + ": cannot remove it: " + ec.message());
            }
        }
    }
    return result;
}

}  // namespace reel
