#pragma once
// A Sequence is an animation that can be evaluated at any time into a FrameScene. The renderer
// sees only this interface, so glTF animations, per-frame OBJ sequences, procedural clips and
// plain static meshes are rendered by the same frame loop.

#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include "sequences/frame_scene.h"
#include "sequences/rig.h"

namespace reel {

class Sequence {
  public:
    virtual ~Sequence();

    // The scene at `time_s` seconds from the start of the animation. Deterministic: the same
    // time gives byte-identical triangles. Times past duration_s() are allowed (clips may
    // loop or hold their last pose; static scenes ignore the time).
    virtual FrameScene evaluate(double time_s) const = 0;

    // The natural length of the animation in seconds; 0 for a static scene. The job's default
    // frame range covers [0, duration_s()) at the job's fps (one frame when 0).
    virtual double duration_s() const = 0;

    // One line for logs and `reel info`, e.g. "builtin:demo (procedural clip, 2 s)".
    virtual std::string description() const;

    // Sequences whose geometry is a rig (a glTF scene: vertices that only a pose moves) return
    // it here, the same for every frame; the renderer uploads it once and poses it on the
    // device (renderer/trace/device_rig.h), so that per frame only the pose crosses to the device.
    // Null (the default) for sequences whose triangles come from the host every frame.
    virtual const Rig* rig() const { return nullptr; }

    // For sequences with a rig: the frame at `time_s` without its geometry, which the device
    // computes from `pose` (filled here). The scene has materials, textures, lights and a
    // camera (always set, since there are no host triangles to frame); triangles,
    // material_ids, normals and uvs stay empty. evaluate() gives the same frame on the host.
    // The default throws InternalError: only sequences with a rig are asked.
    virtual FrameScene evaluate_posed(double time_s, RigPose& pose) const;
};

// What a per-frame sequence does for a frame that has no file (the job's frames.missing).
enum class MissingFrames {
    error,  // evaluating the frame is a reel::Error naming the file
    hold,   // the frame shows the nearest earlier file
};

// Choices a job makes inside a scene file (the job's `animation`, `gltf_scene`,
// `camera: {gltf: N}`, `fps`, `frames.missing` and `textures`); renderer/job/job.h
// sequence_options() fills them from a job.
struct SequenceOptions {
    std::string animation;  // glTF animation by name or index; "" = the file's first
    int camera = -1;        // glTF camera index; -1 = the scene's first camera, if any
    double fps = 24.0;      // frame f is at time f / fps; OBJ sequences map time back to files
    MissingFrames missing = MissingFrames::error;  // OBJ sequences only
    // Fields added later go after these, each with an initialiser, so positional initialisers
    // ({animation, camera}) keep their meaning and draw no -Wmissing-field-initializers.
    std::string scene{};  // glTF scene by name or index; "" = the file's default scene
    // glTF textures that cannot be decoded: an error, or skipped with one warning per image.
    BrokenTextures broken_textures{BrokenTextures::error};
};

// Opens a scene spec:
// - a .gltf/.glb file as an animated glTF scene (gltf_sequence.h): the chosen animation,
//   skinning, morph targets, materials, cameras and KHR_lights_punctual,
// - an OBJ frame pattern ("seq/frame_%04d.obj", "seq/frame_####.obj") as a per-frame OBJ
//   sequence (obj_sequence.h): frame f, at time f / options.fps, shows file f,
// - "builtin:<clip>[:key=value,...]" for a procedural clip (procedural_clips.h),
// - any other spec that load_triangles() accepts (an OBJ or glTF file, "builtin:<mesh>"),
//   rendered as a static scene with a camera framing the bounds and a default light: a single
//   .obj file with its .mtl materials and normals (obj_mesh.h load_obj_scene), other meshes in
//   grey Lambert. Builtin meshes that depend on time are evaluated at each frame's time.
// Errors are reel::Error naming the spec. Inputs are read when the sequence is opened.
// Options that the input cannot honour (a camera index > 0, a named animation or a chosen
// glTF scene for a scene without them) are errors, never silently ignored.
// Warnings (e.g. glTF extensions reel ignores) are appended to `warnings` when given.
std::unique_ptr<Sequence> open_sequence(const std::string& spec,
                                        const SequenceOptions& options = {},
                                        std::vector<std::string>* warnings = nullptr);

// The warnings of opening a scene (each names its file) as "warning: ..." lines on `out`, each
// once: what every command that opens a scene prints. Nothing when `out` is null.
void print_scene_warnings(const std::vector<std::string>& warnings, std::FILE* out);

// open_sequence() with its warnings printed to stderr: for the commands that have no other
// place for them (`reel bench`).
std::unique_ptr<Sequence> open_sequence_warning_on_stderr(const std::string& spec,
                                                          const SequenceOptions& options = {});

// A camera that looks at the centre of the triangles' bounds from the front-right and above,
// just far enough that the whole box fits `fov_y` and a 16:9 image, with a 10% margin. Used for
// scenes that bring no camera of their own. For an empty or degenerate soup it looks at the
// origin from (0, 0, 5).
Camera framing_camera(std::span<const Triangle> triangles, float fov_y = 40.0f);

// A frame of a bare triangle soup (an OBJ-less mesh, a builtin, a benchmark's scene), as `reel
// render` draws one: every triangle of one grey Lambert material, default_light(), `camera`.
FrameScene mesh_frame_scene(std::vector<Triangle> triangles, const Camera& camera);

// The light of scenes that bring none: a white directional "key" light from above, behind the
// framing camera's right shoulder, so surfaces facing the camera are lit and shadows fall
// away from it.
Light default_light();

}  // namespace reel
