#pragma once
// Temporaries that a killed render left behind. Frames are written to "<frame>.tmp-<host>-<pid>"
// and renamed (exr_writer.h), so `kill -9` or a power cut can leave only such a file, never a
// partial frame; `reel render --resume` removes them. A temporary is removed only when it was
// written on this host by a process that no longer exists and whose lock (TemporaryLock) is
// free: one of a live process (another shard rendering into the same folder) or of another
// machine (a farm's shared folder, whose processes this one cannot see) is left alone.

#include <map>
#include <string>
#include <vector>

#include "renderer/util/temporary_file.h"

namespace reel {

// Held by a frame's writer for the life of its temporary: creates the file and takes an
// exclusive flock() on it, released when the lock is destroyed (or the process dies, however).
// --resume removes a temporary only when it can take that lock itself, so a live writer whose
// process this one cannot see (another PID namespace under the same host name: containers with
// the host's network or a fixed hostname) keeps its file. Failing to lock is not an error: the
// writer then reports its own failure to write.
class TemporaryLock {
  public:
    explicit TemporaryLock(const std::string& path);
    ~TemporaryLock();
    TemporaryLock(const TemporaryLock&) = delete;
    TemporaryLock& operator=(const TemporaryLock&) = delete;

  private:
    int fd_ = -1;
};

// The parts of a temporary's name: "<target>.tmp-<host>-<pid>"; false for any other name.
struct TemporaryName {
    std::string target;  // the file it was to become
    std::string host;
    long pid = 0;
};
bool parse_temporary_name(const std::string& path, TemporaryName& name);

struct StaleTemporaries {
    std::vector<std::string> removed;  // with the reason, one line each
    std::vector<std::string> kept;     // the same, for temporaries left alone
    // The temporaries of other hosts, by the file each was to become: left alone here, they
    // are removed by whoever takes the frame's claim, which their writer held (frame_loop.h).
    std::multimap<std::string, std::string> other_hosts;
};

// Looks beside every target (a frame's EXR or PNG path) for its temporaries and removes those
// whose writer is gone.
StaleTemporaries remove_stale_temporaries(const std::vector<std::string>& targets);

}  // namespace reel
