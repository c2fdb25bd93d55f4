#pragma once
// The hard numerical cases of the BVH builder (procedural_meshes.h: one-point, identical,
// coplanar, slivers, far, tiny, mixed-scale, degenerate-mix) as renderable clips,
// "builtin:hard-<case>[:key=value,...]". Each takes its mesh's own keys (n, seed, distance,
// scale) plus:
//   ground    1 (default) puts a grey ground quad under the case, scaled to its bounds, so
//             shadows and secondary rays meet the case's scale; 0 renders the case alone
//   duration  seconds of one camera orbit (default 4)
// The case is a Blinn-Phong orange plastic; a directional key light and a point light scaled
// to the bounds light it; the camera circles the bounds' centre once per duration, at the
// distance that frames the bounds (a case of zero extent is framed as a box of side 1 around
// its centre). The triangles do not move: only the view and so the rays change per frame.
// Deterministic like every builtin.

#include <memory>
#include <string>
#include <vector>

#include "kernels/shared/primitive.h"
#include "sequences/frame_scene.h"
#include "sequences/procedural_clips.h"

namespace reel {

// The catalogue entries, in the order of the builtin mesh catalogue.
std::vector<BuiltinClipInfo> hard_case_clip_infos();

// The scene of a case's triangles at time_s: materials 0 (the case) and 1 (ground).
FrameScene hard_case_scene(const std::vector<Triangle>& triangles, bool ground, double time_s,
                           double duration_s);

// Opens clip `clip` (one of hard_case_clip_infos()) with its parsed key values (in the clip's
// key order). `spec` names the clip in descriptions.
std::unique_ptr<Sequence> open_hard_case_clip(const std::string& spec, const BuiltinClipInfo& clip,
                                              const std::vector<double>& values);

}  // namespace reel
