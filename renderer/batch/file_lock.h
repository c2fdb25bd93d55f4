#pragma once
// An exclusive flock() on a small lock file, the one primitive behind everything that several
// `reel render` processes share in one output folder: stats.csv (stats_csv.h), each frame's
// claim (frame_claim.h) and the movie step. The kernel drops the lock when its holder exits,
// however it exits, so a killed render never leaves a lock behind; the file itself stays, and
// is reused by the next holder. On NFS, Linux maps flock() onto the server's POSIX locks
// (NLM for v3, built in for v4), so the lock holds across machines where those work.

#include <string>

namespace reel {

class FileLock {
  public:
    enum class Wait { no, yes };

    // Opens `path` (creating it) and locks it. With Wait::yes, blocks until the lock is free;
    // with Wait::no, a lock held by another open file leaves this one unlocked (locked() is
    // false). Throws Error naming `path` when the file cannot be opened or locking fails for
    // another reason than a holder.
    FileLock(const std::string& path, Wait wait);
    ~FileLock();
    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&&) = delete;
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

    bool locked() const { return fd_ >= 0; }
    const std::string& path() const { return path_; }
    int fd() const { return fd_; }

    // Releases the lock now (the destructor then does nothing).
    void release();

  private:
    std::string path_;
    int fd_ = -1;
};

// Whether another open file holds `path`'s lock now. A missing file is not held.
bool lock_is_held(const std::string& path);

}  // namespace reel
