#pragma once
// `reel info SCENE`: what a scene (or a job's scene) holds and what rendering it needs, found by
// opening it like `reel render` does and evaluating its frames: scenes and animations (glTF),
// the frame list at the job's fps, triangle counts per frame, cameras, lights, materials, and
// the trace program's -D switches (scene_upload.h). Text for people, JSON for scripts.

#include <optional>
#include <string>
#include <vector>

#include "renderer/trace/scene_upload.h"
#include "sequences/frame_scene.h"

namespace reel {

struct SceneInfoOptions {
    std::optional<double> fps;  // frames per second; default the job's, else 24
    int max_samples = 50;       // frames evaluated at most, spread evenly over the frame list
};

struct SceneInfoAnimation {
    int index = -1;
    std::string name;
    double duration_s = 0.0;
    bool chosen = false;  // the animation the job (or the default) renders
    struct Channel {
        int node = -1;
        std::string path;           // translation, rotation, scale, weights
        std::string interpolation;  // STEP, LINEAR, CUBICSPLINE
    };
    std::vector<Channel> channels;
};

// A scene of a glTF file: what a job's gltf_scene can pick.
struct SceneInfoScene {
    int index = -1;
    std::string name;     // may be empty
    bool chosen = false;  // the scene the job (or the file's default) shows
};

struct SceneInfoCamera {
    std::string source;  // "glTF camera 0 (node 2)", "the scene's own", "job camera", "framing"
    bool used = false;   // the camera frame 0 renders with
    bool perspective = true;
};

struct SceneInfoLight {
    Light light;
    std::string source;  // "scene" or "job"
};

struct SceneInfo {
    std::string input;        // the argument: a scene spec or a job file
    std::string job;          // the job file, absolute; "" for a bare scene spec
    std::string scene;        // the scene spec opened
    std::string kind;         // gltf, obj-sequence, obj, builtin-clip, builtin-mesh, mesh
    std::string description;  // Sequence::description()
    std::vector<std::string> warnings;
    double fps = 24.0;
    double duration_s = 0.0;
    std::vector<int> frames;          // the frame list (job_frame_list)
    std::vector<int> sampled_frames;  // the frames evaluated (all when <= max_samples)
    std::size_t triangles_min = 0, triangles_max = 0;
    int triangles_min_frame = 0, triangles_max_frame = 0;
    std::vector<SceneInfoScene> scenes;          // glTF only
    std::vector<SceneInfoAnimation> animations;  // glTF only
    std::vector<SceneInfoCamera> cameras;
    std::vector<SceneInfoLight> lights;  // frame 0's scene lights, then the job's
    std::vector<Material> materials;     // frame 0's
    int textures = 0;                    // frame 0's texture count
    TraceFeatures features;              // union over the sampled frames
    int max_depth = 6;                   // the job's render.max_depth (or the default)
    std::string defines;                 // trace_defines(features, max_depth)
    // OBJ sequences: the file indices found and how many indices between them have no file.
    std::optional<std::pair<long long, long long>> obj_files;
    long long obj_missing = 0;
};

// Opens `input` (a job .yaml/.yml file, whose scene, gltf_scene, animation, camera, fps and
// frames apply, or any scene spec open_sequence() accepts) and evaluates its frames. Errors
// are reel::Error (a scene that does not open, a frame that does not evaluate).
SceneInfo scene_info(const std::string& input, const SceneInfoOptions& options = {});

// Aligned text, one fact per line, lists indented.
std::string scene_info_text(const SceneInfo& info);

// The same as a JSON object (2-space indent), keys in a fixed order.
std::string scene_info_json(const SceneInfo& info);

}  // namespace reel
