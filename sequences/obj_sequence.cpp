#include "sequences/obj_sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "kernels/host/error.h"
#include "sequences/obj_mesh.h"

namespace reel {
namespace {

// Gap warnings name at most this many runs of missing frames, then "and N more".
constexpr std::size_t kListedGaps = 8;

std::shared_ptr<const FrameScene> load_frame(const std::string& path) {
    return std::make_shared<const FrameScene>(load_obj_scene(path));
}

// "3, 7-9, 12" for the indices missing between the first and the last file.
std::string gap_list(const std::vector<long long>& indices, long long* missing_count) {
    std::string s;
    std::size_t runs = 0;
    *missing_count = 0;
    for (std::size_t i = 1; i < indices.size(); ++i) {
        const long long lo = indices[i - 1] + 1, hi = indices[i] - 1;
        if (lo > hi) continue;
        *missing_count += hi - lo + 1;
        if (++runs > kListedGaps) continue;
        s += (s.empty() ? "" : ", ") + std::to_string(lo);
        if (hi > lo) s += "-" + std::to_string(hi);
    }
    if (runs > kListedGaps) s += " and " + std::to_string(runs - kListedGaps) + " more runs";
    return s;
}

// A static scene: one file loaded once, shown at every time.
class ObjFileSequence : public Sequence {
  public:
    ObjFileSequence(std::string path, std::vector<std::string>* warnings)
        : path_(std::move(path)), scene_(load_obj_scene(path_, warnings)) {
        scene_.lights.push_back(default_light());
        scene_.camera = framing_camera(scene_.triangles);
    }
    FrameScene evaluate(double) const override { return scene_; }
    double duration_s() const override { return 0.0; }
    std::string description() const override {
        return path_ + " (static OBJ, " + std::to_string(scene_.triangles.size()) + " triangles, " +
               std::to_string(scene_.materials.size()) + " materials)";
    }

  private:
    std::string path_;
    FrameScene scene_;
};

}  // namespace

ObjSequence::ObjSequence(const std::string& pattern, const ObjSequenceOptions& options,
                         std::vector<std::string>* warnings)
    : pattern_(FramePattern::parse(pattern)), options_(options) {
    if (!(options_.fps > 0.0) || !std::isfinite(options_.fps))
        throw InternalError("internal error: OBJ sequence fps must be positive");
    indices_ = pattern_.scan();
    if (indices_.empty()) {
        const std::filesystem::path folder = std::filesystem::path(pattern_.path(0)).parent_path();
        const bool folder_exists = folder.empty() || std::filesystem::is_directory(folder);
        throw Error(FileLoc{pattern}, folder_exists
                                          ? "no file matches the frame pattern (e.g. " +
                                                pattern_.path(0) + ", " + pattern_.path(1) + ")"
                                          : "no such folder: " + folder.string());
    }
    const long long first = indices_.front();
    // tinyobjloader's notes (a missing .mtl, ...) are kept for the first file only; later
    // files are exported the same way, so repeating them per frame would only be noise.
    std::vector<std::string> first_warnings;
    cached_ =
        std::make_shared<const FrameScene>(load_obj_scene(pattern_.path(first), &first_warnings));
    cached_file_ = first;
    camera_ = framing_camera(cached_->triangles);
    long long missing = 0;
    const std::string gaps = gap_list(indices_, &missing);
    if (warnings != nullptr) {
        warnings->insert(warnings->end(), first_warnings.begin(), first_warnings.end());
        if (missing > 0)
            warnings->push_back(
                std::to_string(missing) + " frame(s) between files " + std::to_string(first) +
                " and " + std::to_string(indices_.back()) + " have no file (" + gaps + "): " +
                (options_.missing == MissingFrames::hold
                     ? "they show the nearest earlier file (frames.missing: hold)"
                     : "rendering them is an error (frames.missing: hold shows the nearest "
                       "earlier file instead)"));
    }
}

ObjSequence::~ObjSequence() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (pending_.valid()) pending_.wait();
}

long long ObjSequence::file_for_frame(long long frame) const {
    const auto it = std::upper_bound(indices_.begin(), indices_.end(), frame);
    if (it == indices_.begin()) return -1;  // before the first file
    const long long earlier = *(it - 1);
    if (earlier == frame) return frame;
    return options_.missing == MissingFrames::hold ? earlier : -1;
}

double ObjSequence::duration_s() const {
    return static_cast<double>(indices_.back() + 1) / options_.fps;
}

std::string ObjSequence::description() const {
    long long missing = 0;
    gap_list(indices_, &missing);
    char fps[32];
    std::snprintf(fps, sizeof fps, "%g fps", options_.fps);
    std::string s = pattern_.pattern() + " (OBJ sequence, files " +
                    std::to_string(indices_.front()) + ".." + std::to_string(indices_.back());
    if (missing > 0)
        s += ", " + std::to_string(missing) + " missing" +
             (options_.missing == MissingFrames::hold ? " (held)" : "");
    return s + ", " + fps + ")";
}

std::shared_ptr<const FrameScene> ObjSequence::take_or_load(long long file) const {
    if (file == cached_file_ && cached_) return cached_;
    if (pending_.valid()) {
        if (pending_file_ == file) {
            pending_file_ = -1;
            return pending_.get();  // rethrows the prefetch's load error for this frame
        }
        // A guess that missed (the caller jumped): wait for it and drop it. Its error, if any,
        // belongs to a file nobody asked for yet; loading that file again reports it then.
        try {
            pending_.get();
        } catch (const std::exception&) {
        }
        pending_file_ = -1;
    }
    return load_frame(pattern_.path(file));
}

void ObjSequence::start_prefetch(long long frame) const {
    const long long file = file_for_frame(frame);
    if (file < 0 || file == cached_file_) return;
    if (pending_.valid()) {
        if (pending_file_ == file) return;
        try {
            pending_.get();
        } catch (const std::exception&) {
        }
    }
    pending_file_ = file;
    pending_ = std::async(std::launch::async, load_frame, pattern_.path(file));
}

FrameScene ObjSequence::evaluate(double time_s) const {
    if (!std::isfinite(time_s))
        throw Error(FileLoc{pattern_.pattern()}, "frame time is not finite");
    // Frame f is evaluated at f / fps; rounding undoes that division exactly for every f.
    const double scaled = std::round(time_s * options_.fps);
    const long long frame = scaled < -1e15 ? -1 : static_cast<long long>(scaled);

    const std::lock_guard<std::mutex> lock(mutex_);
    const long long file = file_for_frame(frame);
    if (file < 0) {
        const long long first = indices_.front();
        const std::string hint =
            frame < first ? "the files start at " + std::to_string(first) +
                                ": set frames.start: " + std::to_string(first)
                          : "set frames.missing: hold to show the nearest earlier file instead";
        throw Error(FileLoc{frame < 0 ? pattern_.pattern() : pattern_.path(frame)},
                    "no such file: frame " + std::to_string(frame) + " of the OBJ sequence " +
                        pattern_.pattern() + " (" + hint + ")");
    }
    std::shared_ptr<const FrameScene> scene = take_or_load(file);
    cached_file_ = file;
    cached_ = scene;
    if (last_frame_ >= 0 && frame > last_frame_) stride_ = frame - last_frame_;
    last_frame_ = frame;
    if (options_.prefetch) start_prefetch(frame + stride_);

    FrameScene out = *scene;
    out.lights.push_back(default_light());
    out.camera = camera_;
    return out;
}

std::unique_ptr<Sequence> open_obj_file(const std::string& path,
                                        std::vector<std::string>* warnings) {
    return std::make_unique<ObjFileSequence>(path, warnings);
}

}  // namespace reel
