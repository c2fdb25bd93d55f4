#pragma once
// Procedural clips built into the binary: whole animated scenes (geometry, materials, lights,
// camera) named "builtin:<clip>[:key=value,...]". They need no files, so the default job and
// the tests run on a fresh machine. Like the builtin meshes (builtin_meshes.h), every clip is
// deterministic: the same spec and time give byte-identical scenes. The catalogue holds demo
// (below) and the hard numerical cases as scenes, hard-<case> (hard_case_clips.h).

#include <memory>
#include <string>
#include <vector>

#include "sequences/builtin_meshes.h"
#include "sequences/frame_scene.h"
#include "sequences/sequence.h"

namespace reel {

struct DemoClipParams {
    double detail = 1.0;    // tessellation factor; triangles grow about linearly (~28K at 1)
    double duration = 2.0;  // seconds of one loop: the clip repeats seamlessly after this
};

// builtin:demo, the default job's clip. Every shading feature, moving and deforming:
// - a checkered ground plane (two Lambert materials alternating by material id),
// - a twisting, bulging rounded-square column (deformed every frame, smooth vertex normals,
//   Blinn-Phong highlight),
// - a mirror sphere and a glass torus (transmission 1, ior 1.5) orbiting the column,
// - a small emissive sphere circling further out,
// - a spot light and a directional light, both casting shadows,
// - a camera swaying around the scene.
// All motion is periodic in `duration`, so frame 0 follows the last frame without a jump.
FrameScene demo_clip_scene(const DemoClipParams& params, double time_s);

// The clip catalogue, in a fixed order; keys use the builtin meshes' BuiltinKey.
struct BuiltinClipInfo {
    std::string name;  // "demo"
    std::string help;  // one line
    std::vector<BuiltinKey> keys;
};
const std::vector<BuiltinClipInfo>& builtin_clips();

// Whether "builtin:<name>..." names a clip (as opposed to a builtin mesh).
bool is_builtin_clip_spec(const std::string& spec);

// Parses the spec strictly (unknown clip, unknown or repeated keys, bad or out-of-range
// values are reel::Errors naming the spec and listing the keys) and returns the clip.
std::unique_ptr<Sequence> open_builtin_clip(const std::string& spec);

// Multi-line help: one "name[:key=default,...]  help" line per clip.
std::string builtin_clips_help();

}  // namespace reel
