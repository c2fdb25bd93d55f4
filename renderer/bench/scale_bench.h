#pragma once
// `reel bench scale`: build time and SAH cost against triangle count, every builder side by
// side in one run (interleaved repetitions, so a noisy machine slows all builders alike).
// The points are a procedural size sweep (a builtin mesh with an n key), the same sizes of a
// scene of real meshes instanced at random poses (--instance), and real mesh files, each one
// point at its own triangle count.
// Writes scale.csv (with Mtris/s, the ratios to Embree's rtcBuildBVH at HIGH and to its scene
// builds, every tree's primary cast and so the frame of build + cast, and the gpu builder's
// modelled bytes moved, and each tree's image error against a reference tree's), machine.csv
// and its plots (renderer/bench/scale_plots.h): scale.png, scale_frame_error.png and
// scale_front.png.

#include <string>
#include <vector>

namespace reel {

// The builders `reel bench scale` and `reel bench trace` compare by default: gpu,
// binned-cpu, sweep, embree (HIGH) and embree-medium, the last two only when reel is built
// with Embree.
std::vector<std::string> default_bench_builders();

// `reel bench scale` also times Embree's own scene builds, the builds an Embree user gets:
// the speed anchors. "embree-scene" (renderer/bench/embree_scene.h) builds a new scene at the
// default quality (MEDIUM) per round; "embree-scene-low" (renderer/bench/embree_dynamic_scene.h)
// is the per-frame loop: one dynamic LOW scene kept across rounds, its vertex buffer rewritten
// (with the same triangles: every round builds the same frame, as for the builders) and
// updated before each build, after a warm-up frame. Their trees are Embree's, which reel
// cannot read, so their rows have no SAH and no validity; instead each round casts the
// primary rays that reel's cast would shoot at this point (the framing camera of the
// triangles, cast_width x cast_height at spp cast_spp, as `reel bench trace` frames a scene
// without a camera) into the tree just built, with rtcIntersect1 on anchor_threads
// std::threads (renderer/bench/embree_cast.h). These are every builder's name and the
// anchors', and the default list (the anchors after default_bench_builders()).
std::vector<std::string> scale_contender_names();
std::vector<std::string> default_scale_builders();

struct ScaleOptions {
    std::string mesh = "builtin:sphere-field";  // procedural: a builtin with an n key
    std::vector<int> sizes = {1000, 10000, 100000, 1000000, 4000000};
    std::vector<std::string> files;  // .obj/.gltf/.glb, each a point at its own size
    // Meshes instanced at random poses into one more point per size (instanced_meshes.h).
    std::vector<std::string> instance_files;
    std::vector<std::string> builders = default_scale_builders();
    int repeat = 3;
    int sweep_limit = 1100000;  // sweep is the quality oracle, not a contender: skip it above
    std::string device = "any";
    std::string platform;  // device.platform; empty: reel's order
    std::string out;       // folder for scale.csv; none when empty
    // Also predict the gpu and lbvh builders' builds on this GPU (gpu_time_model.h,
    // lbvh_time_model.h) into gpu_model.csv.
    std::string gpu_model;
    // The scene anchors' primary cast: rays and rtcIntersect1's threads, as `reel bench trace`.
    int cast_width = 640, cast_height = 360, cast_spp = 1;
    // Also trace every builder's tree with the Whitted kernel at spp 1, 4 and 16 (the cast's
    // width and height, the scene drawn as `reel render` draws a mesh: mesh_frame_scene()).
    bool whitted = false;
    int anchor_threads = 2;
    // A candidates CSV (renderer/bench/scale_plots.h: builders tried and not kept, as recorded
    // points) drawn into scale_front.png; none when empty. Read before anything is measured.
    std::string candidates;
};

// The columns of scale.csv (the tests pin them). `source` is "procedural", "instanced" or "file";
// `ratio_to_embree` is this builder's median build time over Embree HIGH's on the same mesh
// (nan when embree did not run), `ratio_to_embree_scene` over Embree's scene build's;
// `sah_over_sweep` likewise against the sweep oracle; the
// gpu rows' floors (bytes_floor_ms, launch_floor_ms, ratio_to_floor) use the device limits
// measured in the same run (nan on the host builders' rows). Then, after ratio_to_floor:
// `ratio_to_embree_scene_low`, the build time over embree-scene-low's; `cast_ms`, the median
// over the rounds of the primary cast into the tree each timed build made, and `cast_rays`,
// its rays; `layout_ms`, the median of the 8-wide layout inside reel's casts; `frame_ms`, the
// build and cast medians summed, and `frame_over_low`, that over embree-scene-low's: the
// frame as an Embree per-frame loop would render its primary rays. The scene anchors cast with
// rtcIntersect1 on anchor_threads threads; a builder's tree is cast by reel on the device,
// its 8-wide layout included as the tracer pays it every frame (renderer/bench/primary_cast.h),
// when the run opened one (a device builder is among the builders); without, these columns are
// nan and cast_rays 0 on the builders' rows. layout_ms is nan on the anchors' rows. Last,
// `whitted_ms_spp1`, `_spp4` and `_spp16`: with --whitted, the medians of the Whitted kernel's
// traces of the builder's tree at those spp (layout included, as in stats.csv's trace_ms);
// nan without --whitted and on the anchors' rows. Then each builder's image error, from the
// first timed round's tree against the reference tree at the point (its judged build, the
// warm-up: error_reference_builder()), named in `error_reference`: `hit_mismatch`, the
// fraction of the primary rays whose hit triangle differs from the reference's, and
// `whitted_rmse_spp4`, with --whitted, the RMSE of the spp-4 Whitted image against the
// reference's (renderer/bench/tree_error.h). The reference's own row shows its builds'
// repeatability. Empty and nan on the anchors' rows, without a device (no casts) and where
// the reference builder did not run.
const std::vector<std::string>& scale_csv_columns();

// The builder whose tree the image errors at a point are measured against, of the builders
// that ran there: sweep (the quality oracle), else gpu; empty when neither ran.
std::string error_reference_builder(const std::vector<std::string>& builders);

// "builtin:NAME[:k=v,...]" with n=`size` added as one more key.
std::string sized_builtin_spec(const std::string& mesh, int size);

void run_scale_bench(const ScaleOptions& options);

}  // namespace reel
