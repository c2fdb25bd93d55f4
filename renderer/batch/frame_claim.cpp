#include "renderer/batch/frame_claim.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "kernels/host/error.h"
#include "renderer/batch/stale_temporaries.h"

namespace reel {
namespace {

std::string holder_of(const std::string& path) {
    std::ifstream in(path);
    std::string text;
    std::getline(in, text);
    return text.empty() ? "another process" : text;
}

// Whether `lock` is on the file that `path` names now: the last holder may have removed the
// file between our open() and our flock(), and a lock on a removed file claims nothing.
bool still_linked(const FileLock& lock) {
    struct stat held {};
    struct stat named {};
    return ::fstat(lock.fd(), &held) == 0 && ::stat(lock.path().c_str(), &named) == 0 &&
           held.st_dev == named.st_dev && held.st_ino == named.st_ino;
}

}  // namespace

std::string claim_path(const std::string& exr_path) { return exr_path + ".claim"; }

std::optional<FrameClaim> FrameClaim::try_take(const std::string& exr_path, std::string* holder) {
    const std::string path = claim_path(exr_path);
    // Each retry follows a holder that finished between our open() and flock(); a few are plenty.
    for (int attempt = 0; attempt < 16; ++attempt) {
        FileLock lock(path, FileLock::Wait::no);
        if (!lock.locked()) {
            if (holder) *holder = holder_of(path);
            return std::nullopt;
        }
        if (!still_linked(lock)) continue;
        const std::string text =
            "process " + std::to_string(::getpid()) + " on " + temporary_host_name() + "\n";
        if (::ftruncate(lock.fd(), 0) != 0 ||
            ::pwrite(lock.fd(), text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
            throw Error(FileLoc{path}, "cannot write the frame's claim");
        return FrameClaim(std::move(lock));
    }
    throw Error(FileLoc{path},
                "the claim file keeps disappearing; is another program removing it?");
}

FrameClaim::~FrameClaim() {
    if (!lock_.locked()) return;  // moved from
    ::unlink(lock_.path().c_str());
    lock_.release();
}

bool frame_is_claimed(const std::string& exr_path) { return lock_is_held(claim_path(exr_path)); }

}  // namespace reel
