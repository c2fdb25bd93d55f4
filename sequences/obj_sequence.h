#pragma once
// Per-frame OBJ sequences: one .obj file (with its .mtl) per frame, named by a frame pattern
// (frame_pattern.h), as exported by Blender, Houdini or a simulation.
//
// Frames and files: frame f of the job, at time f / fps, shows file index f; evaluate(t) loads
// file round(t * fps). duration_s() is (last index + 1) / fps, so a job without frames.end
// renders frames 0..last index (job_frame_list). A sequence whose files start at 1 therefore
// needs frames.start: 1; frame 0 is then an error that says so.
//
// Missing files (an index with no file, before, between or after the files found when the
// sequence was opened): with MissingFrames::error, evaluating that frame throws a reel::Error
// naming the file; with MissingFrames::hold, it shows the nearest earlier file (a frame
// before the first file is still an error; frames after the last file hold the last one).
// Gaps between files are listed once, as a warning, when the sequence is opened.
//
// Loading overlaps rendering: after each evaluate() the sequence starts loading the file of
// the frame it expects next (the same step as between the last two calls, +1 at first) on a
// background thread, and the next evaluate() takes that result when its frame is the one
// expected. The loaded scene is the same either way (a file's scene depends on the file
// only), so prefetching changes timing, never pixels. A load error of a prefetched file is
// reported by the evaluate() that needs that file, never earlier.

#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sequences/frame_pattern.h"
#include "sequences/sequence.h"

namespace reel {

struct ObjSequenceOptions {
    double fps = 24.0;
    MissingFrames missing = MissingFrames::error;
    bool prefetch = true;  // false: load each file in evaluate() (tests compare the two)
};

class ObjSequence : public Sequence {
  public:
    // Scans the pattern's folder and loads the first file (for the camera, which frames it and
    // stays fixed, and to fail early on a broken first file). Errors: a bad pattern, no file
    // matching it, a first file that does not load. Gap warnings go to `warnings`.
    ObjSequence(const std::string& pattern, const ObjSequenceOptions& options,
                std::vector<std::string>* warnings = nullptr);
    ~ObjSequence() override;

    // Thread-safe (one mutex); the frame loop calls it from one thread.
    FrameScene evaluate(double time_s) const override;
    double duration_s() const override;
    // "seq/frame_%04d.obj (OBJ sequence, files 1..48, 2 missing: held, 24 fps)"
    std::string description() const override;

    const FramePattern& pattern() const { return pattern_; }
    // The file indices found when the sequence was opened, ascending (never empty).
    const std::vector<long long>& file_indices() const { return indices_; }
    // The file index a frame shows: itself, or with hold the nearest earlier file; -1 when the
    // frame has no file (error mode, or before the first file).
    long long file_for_frame(long long frame) const;

  private:
    std::shared_ptr<const FrameScene> take_or_load(long long file) const;
    void start_prefetch(long long frame) const;

    FramePattern pattern_;
    ObjSequenceOptions options_;
    std::vector<long long> indices_;
    Camera camera_;

    mutable std::mutex mutex_;
    // The last file evaluate() used, kept so that held frames and repeated times reuse it.
    mutable long long cached_file_ = -1;
    mutable std::shared_ptr<const FrameScene> cached_;
    mutable long long pending_file_ = -1;  // the file being prefetched, -1 for none
    mutable std::future<std::shared_ptr<const FrameScene>> pending_;
    mutable long long last_frame_ = -1;  // the previous evaluate()'s frame
    mutable long long stride_ = 1;       // the expected step to the next frame
};

// A single .obj file as a static scene (duration 0): load_obj_scene() with a framing camera and
// the default light.
std::unique_ptr<Sequence> open_obj_file(const std::string& path,
                                        std::vector<std::string>* warnings = nullptr);

}  // namespace reel
