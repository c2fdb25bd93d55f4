#include "renderer/batch/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "kernels/host/error.h"

namespace reel {

FileLock::FileLock(const std::string& path, Wait wait) : path_(path) {
    // O_RDWR, not O_RDONLY: NFS implements flock() as a POSIX write lock, which needs a file
    // open for writing.
    // 0666 (less the umask): on a folder that several users render into, each must be able to
    // open the others' lock files.
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
        throw Error(FileLoc{path},
                    std::string("cannot open the lock file: ") + std::strerror(errno));
    int rc;
    do {
        rc = ::flock(fd, LOCK_EX | (wait == Wait::no ? LOCK_NB : 0));
    } while (rc != 0 && errno == EINTR);
    if (rc == 0) {
        fd_ = fd;
        return;
    }
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK && wait == Wait::no) return;
    throw Error(FileLoc{path}, std::string("cannot lock: ") + std::strerror(error) +
                                   " (the folder's file system must support flock)");
}

FileLock::~FileLock() { release(); }

FileLock::FileLock(FileLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
    other.fd_ = -1;
}

void FileLock::release() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

bool lock_is_held(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    // Another user's file may be read-only to us; a local flock() works on that too.
    if (fd < 0 && errno == EACCES) fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return held;
}

}  // namespace reel
