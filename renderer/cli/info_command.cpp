// `reel info SCENE`: glTF scenes and animations, frames, triangle counts, cameras, lights,
// materials and the renderer features a scene (or a job's scene) needs (renderer/job/scene_info.h).

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "renderer/cli/commands.h"
#include "renderer/job/scene_info.h"

namespace reel {
namespace {

struct InfoOptions {
    std::string scene;
    double fps = 24.0;
    bool fps_given = false;
    int samples = 50;
    bool json = false;
};

void run_info(const InfoOptions& o) {
    SceneInfoOptions options;
    if (o.fps_given) options.fps = o.fps;
    options.max_samples = o.samples;
    const SceneInfo info = scene_info(o.scene, options);
    const std::string text = o.json ? scene_info_json(info) : scene_info_text(info);
    std::fputs(text.c_str(), stdout);
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<InfoOptions>();
    auto* cmd = app.add_subcommand("info",
                                   "Describe a scene: glTF scenes and animations, frames, "
                                   "triangles per frame, cameras, lights, "
                                   "materials and the renderer features it needs");
    cmd->add_option("scene", o->scene,
                    "a job .yaml (its scene, fps and frames), a .gltf/.glb or .obj file, an OBJ "
                    "frame pattern (seq/f_%04d.obj, seq/f_####.obj) or builtin:<name>")
        ->required();
    auto* fps = cmd->add_option("--fps", o->fps, "frames per second (default: the job's, else 24)")
                    ->check(CLI::PositiveNumber);
    cmd->add_option("--samples", o->samples,
                    "frames evaluated at most for the triangle counts and features (spread "
                    "evenly, first and last included)")
        ->capture_default_str()
        ->check(CLI::Range(2, 100000));
    cmd->add_flag("--json", o->json, "print JSON instead of text");
    cmd->callback([o, fps, &exit_code] {
        o->fps_given = fps->count() > 0;
        run_info(*o);
        exit_code = 0;
    });
}

}  // namespace reel
