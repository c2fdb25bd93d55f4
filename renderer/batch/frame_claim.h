#pragma once
// A frame's claim: "<frame>.exr.claim" beside its EXR, locked (file_lock.h) by the process that
// renders the frame, from before the frame is evaluated until its EXR, preview and stats.csv
// row are all on disk. Several `reel render --resume` processes on one output folder (a farm's
// shared folder, a requeued task beside its old self) thus render each frame once: each takes
// the next frame that has neither an EXR nor a live claim. A claim whose holder died, however,
// is free at once, because the kernel drops the lock; the file names its holder, for messages.
// The holder removes the file when it is done; a dead holder's file is reused by the next.

#include <optional>
#include <string>

#include "renderer/batch/file_lock.h"

namespace reel {

// Where the claim of the frame whose EXR is `exr_path` lives.
std::string claim_path(const std::string& exr_path);

class FrameClaim {
  public:
    // Claims the frame. Nothing when a live process holds the claim; `holder`, if given, then
    // gets what the claim file says of it ("process 123 on host"). Throws Error when the claim
    // file cannot be made.
    static std::optional<FrameClaim> try_take(const std::string& exr_path,
                                              std::string* holder = nullptr);

    // Removes the claim file, then releases the lock, in that order: a process waiting to lock
    // the file must find it gone, not take a claim that is over.
    ~FrameClaim();
    FrameClaim(FrameClaim&&) noexcept = default;
    FrameClaim(const FrameClaim&) = delete;
    FrameClaim& operator=(const FrameClaim&) = delete;

  private:
    explicit FrameClaim(FileLock lock) : lock_(std::move(lock)) {}
    FileLock lock_;
};

// Whether a live process holds the frame's claim now.
bool frame_is_claimed(const std::string& exr_path);

}  // namespace reel
