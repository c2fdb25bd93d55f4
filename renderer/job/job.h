#pragma once
// A render job: the YAML job file of DESIGN.md ("Job file") parsed into typed settings, with a
// default for every key except `scene`. Parsing is strict and happens before any work: unknown
// keys (with a "did you mean" for near misses), wrong types and out-of-range values are
// reel::Errors whose FileLoc names the file, the 1-based line and column, and the key path
// ("image.width"). `--set key.path=value` overrides are applied to the document before it is
// validated, so they are typed and checked exactly like the file's own values.

#include <optional>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "kernels/host/device_choice.h"
#include "kernels/host/error.h"
#include "renderer/trace/frame_renderer.h"
#include "renderer/util/render_settings.h"
#include "sequences/frame_scene.h"
#include "sequences/sequence.h"

namespace reel {

// The largest frame number a job (and a golden manifest) may name: ~4.8 days at 24 fps; it
// bounds the frame list.
inline constexpr long long kMaxFrame = 9'999'999;

struct FrameRange {
    int start = 0;           // first frame number, >= 0
    std::optional<int> end;  // last frame, inclusive; default: the scene's last frame
    int step = 1;            // >= 1
};

// camera: {gltf: N} picks a camera of the scene; {position, look_at, up, fov_y} sets one.
// With neither, the scene's own camera is used, or one that frames the scene.
struct JobCamera {
    std::optional<int> gltf;     // index among the scene's cameras
    std::optional<Camera> pose;  // explicit camera; fov_y in degrees
};

// output.movie: what is made from the frames' sRGB PNG previews once every frame of a render
// is on disk (renderer/preview/). `movie: true` is the defaults below; a mapping sets keys.
struct MovieOutput {
    bool mp4 = true;            // movie.mp4: H.264 (libx264), yuv420p, the job's fps
    bool gif = false;           // movie.gif: an animated GIF at the job's fps
    bool contact_sheet = true;  // contact_sheet.png: every k-th frame in a grid, numbered
    int every = 0;              // the contact sheet's k; 0 picks the smallest k that keeps
                                // the sheet to 24 thumbnails
};

struct JobOutput {
    std::string dir = "out";                 // resolved against the job file's folder
    std::string pattern = "frame_%04d.exr";  // one %d conversion; inside dir; ends in .exr
    std::string stats = "stats.csv";         // inside dir
    bool half = true;                        // 16-bit half EXR channels, else 32-bit float
    bool preview = false;                    // an sRGB PNG beside each EXR
    std::optional<MovieOutput> movie;        // unset: no movie (movie: false, the default)

    // The frame loop writes the PNG previews for output.preview, and for output.movie, which
    // is made from them.
    bool writes_previews() const { return preview || movie.has_value(); }
};

// bvh.builder: auto: each frame is built with the device builder that a cost model learned
// from the frames before predicts is fastest for it (renderer/batch/builder_choice.h).
inline constexpr const char* kAutoBuilder = "auto";

struct Job {
    std::string path;            // the job file, absolute ("" for a job made in code)
    std::string scene;           // a spec for open_sequence(); file paths resolved and absolute
    FileLoc scene_loc;           // where `scene` was set, for errors found when the scene is opened
    int animation_index = 0;     // glTF animation by index ...
    std::string animation_name;  // ... or by name, when non-empty
    // gltf_scene: the glTF scene shown, by index ... (unset: the file's default scene, which
    // need not be scene 0, so "unset" and 0 differ here, unlike for the animation)
    std::optional<int> gltf_scene_index;
    std::string gltf_scene_name;  // ... or by name, when non-empty
    FrameRange frames;
    // frames.missing: a frame of an OBJ sequence without its file is an error (error), or shows
    // the nearest earlier file (hold). Not in FrameRange, so --frames keeps it.
    MissingFrames missing_frames = MissingFrames::error;
    double fps = 24.0;  // frame f is evaluated at time f / fps seconds
    // textures: a glTF texture that cannot be decoded stops the job (error), or is left out
    // with one warning per image (skip-broken).
    BrokenTextures broken_textures = BrokenTextures::error;
    JobCamera camera;
    RenderSettings render;      // image.{width,height,spp} and render.{max_depth,...}
    std::vector<Light> lights;  // added to the scene's own lights; cone angles in radians
    // bvh.builder: gpu, lbvh, a host reference builder, or kAutoBuilder.
    std::string builder = default_frame_builder();
    BuildSettings bvh;
    DeviceRequest device;  // device.type, device.platform
    JobOutput output;
};

// Reads and validates a job file; `overrides` are "key.path=value" strings (--set).
// Relative paths in the file (scene, output.dir) resolve against the file's folder; relative
// paths given by --set resolve against the current directory, as a shell user expects.
Job load_job(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text; `path` names the file in errors and anchors relative paths.
Job parse_job(const std::string& yaml_text, const std::string& path,
              const std::vector<std::string>& overrides = {});

// The resolved job as a job file (every key, defaults included) that parse_job() accepts.
std::string job_to_yaml(const Job& job);

// "A-B", "A-B:step" or "A" (--frames). Errors name `source` ("--frames").
FrameRange parse_frame_range(const std::string& text, const std::string& source = "--frames");

// What the job chooses inside its scene, for open_sequence(job.scene, ...): the animation
// (index 0 as "", the sequence's default), the glTF scene ("" when unset), camera: {gltf: N},
// fps, frames.missing and textures.
SequenceOptions sequence_options(const Job& job);

// The frame numbers to render: job.frames, with a missing end taken from the scene's length
// (round(duration_s * fps) frames from 0; a static scene has one frame).
std::vector<int> job_frame_list(const Job& job, double duration_s);

// "0, 1, 2": a frame list on one line, for messages and dry runs.
std::string frame_list_text(const std::vector<int>& frames);

// An empty string when `pattern` is a valid output.pattern, else what is wrong with it.
std::string frame_pattern_error(const std::string& pattern);

// The EXR path of `frame`: output.dir / (output.pattern formatted with the frame number).
std::string frame_path(const Job& job, int frame);
std::string stats_path(const Job& job);  // output.dir / output.stats

}  // namespace reel
