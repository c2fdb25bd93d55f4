#include "renderer/bench/scale_bench.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "bvh/builder.h"
#include "bvh/device_bvh.h"
#include "bvh/lbvh_builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "kernels/host/context.h"
#include "kernels/host/error.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/bytes_model.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/device_upload.h"
#include "renderer/bench/embree_cast.h"
#include "renderer/bench/embree_dynamic_scene.h"
#include "renderer/bench/embree_scene.h"
#include "renderer/bench/gpu_time_model.h"
#include "renderer/bench/instanced_meshes.h"
#include "renderer/bench/lbvh_time_model.h"
#include "renderer/bench/primary_cast.h"
#include "renderer/bench/scale_plots.h"
#include "renderer/bench/tree_error.h"
#include "renderer/plot/csv_table.h"
#include "renderer/plot/plot.h"
#include "renderer/trace/scene_upload.h"
#include "renderer/trace/tracer.h"
#include "renderer/util/format.h"
#include "renderer/util/median.h"
#include "sequences/mesh_input.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// One point of the sweep: a procedural size or a mesh file.
struct ScalePoint {
    std::string mesh;    // the CSV's mesh column: the builtin name, the file as given, or
                         // "instanced:" and the instanced files' names
    std::string source;  // "procedural" | "file" | "instanced"
    std::string spec;    // what load_triangles() reads (procedural, file)
    std::vector<Triangle> triangles;  // files: loaded up front; the others when their turn comes
    int size = 0;                     // instanced: the triangles asked for
};

// The samples per pixel of --whitted's traces: scale.csv's whitted_ms_spp* columns.
constexpr std::array<int, 3> kWhittedSpp = {1, 4, 16};
// The one of them whose image is set against the reference tree's: whitted_rmse_spp4.
constexpr std::size_t kErrorSpp = 1;
static_assert(kWhittedSpp[kErrorSpp] == 4, "scale.csv names whitted_rmse_spp4");

// What a tree's cast and traces are set against the reference tree's with: the primary
// hits and, with --whitted, the spp-4 image.
struct TreeOutputs {
    std::vector<int> prims;
    Image whitted;
};

struct ScaleRow {
    const ScalePoint* point = nullptr;
    int triangles = 0;
    std::string builder;
    std::vector<double> ms;
    BuildTimings last;
    double sah = kNan;  // nan for the Embree scene anchors, whose trees reel cannot read
    double bytes = 0;   // modelled bytes moved per build (gpu only, renderer/bench/bytes_model.h)
    bool valid = false;
    bool has_tree = true;
    std::optional<GpuBuildPrediction> prediction;  // with --gpu-model, for gpu and lbvh
    std::string prediction_stages;  // lbvh's: where its predicted time goes (lbvh_stages_text)
    // The primary cast into the tree of each timed build, one per round: rtcIntersect1 for
    // the scene anchors; reel's cast for a builder's tree when a device is open, its 8-wide
    // layout included (as the tracer pays it per frame) and also kept alone.
    std::vector<double> cast_ms, layout_ms;
    long long cast_rays = 0;
    // With --whitted: the Whitted kernel's trace of the same tree, layout included, per round,
    // at each of kWhittedSpp.
    std::array<std::vector<double>, kWhittedSpp.size()> whitted_ms;
    // The first timed tree's image error against the reference tree's (error_reference_builder;
    // empty and nan where none was measured): its primary hits and, with --whitted, spp-4 RMSE.
    std::string error_reference;
    double hit_mismatch = kNan, whitted_rmse_spp4 = kNan;
};

// What a builder's tree is cast and traced with: the device, reel's caster and tracer, and the
// point's triangles on the device (and as a frame, for the tracer). Only when the run opened
// a device (a device builder is among the contenders).
struct ReelFrame {
    ReelFrame(ClContext& cl, PrimaryCaster& caster, Tracer* tracer, DeviceTriangles triangles,
              FrameScene scene, RenderSettings settings)
        : cl(cl),
          caster(caster),
          tracer(tracer),
          triangles(std::move(triangles)),
          scene(std::move(scene)),
          settings(settings) {}

    ClContext& cl;
    PrimaryCaster& caster;
    Tracer* tracer;  // with --whitted
    DeviceTriangles triangles;
    FrameScene scene;  // the framing camera; with --whitted the triangles as a mesh frame
    RenderSettings settings;
    GrowingBuffer nodes, indices;  // the host trees, uploaded for the cast

    // `tree`'s primary cast (device time, layout included, and the layout's) into `row`, and
    // with a tracer its Whitted traces; only timed when `timed`. With `outputs`, the hits and
    // the spp-4 image go there.
    void cast_and_trace(const Bvh& tree, ScaleRow& row, bool timed,
                        TreeOutputs* outputs = nullptr) {
        const DeviceBvh bvh = upload(cl, tree, nodes, indices);
        PrimaryHits hits = caster.cast(triangles.buffer, bvh, *scene.camera, settings);
        if (timed) {
            row.cast_ms.push_back(hits.cast_ms);
            row.layout_ms.push_back(hits.layout_ms);
        }
        if (outputs) outputs->prims = std::move(hits.prims);
        if (!tracer) return;
        for (std::size_t i = 0; i < kWhittedSpp.size(); ++i) {
            RenderSettings whitted = settings;
            whitted.spp = kWhittedSpp[i];
            TraceStats stats;
            Image image =
                tracer->render(scene, triangles.buffer, bvh, *scene.camera, whitted, &stats);
            if (timed) row.whitted_ms[i].push_back(stats.trace_ms);
            if (outputs && i == kErrorSpp) outputs->whitted = std::move(image);
        }
    }
};

// One contender of a point: a builder (make_builder) or one of Embree's own scene builds,
// which have a time and a tree that Embree casts into but reel cannot judge
// (renderer/bench/embree_scene.h, renderer/bench/embree_dynamic_scene.h).
struct Contender {
    std::unique_ptr<Builder> builder;
    std::unique_ptr<EmbreeScene> scene;             // embree-scene: a new scene per build
    std::unique_ptr<EmbreeDynamicScene> low_scene;  // embree-scene-low: one kept scene

    // One build; its timings (the scenes': wall time of their commits).
    BuildTimings build(std::span<const Triangle> tris, Bvh* tree) {
        BuildTimings t;
        if (scene) {
            t.total_ms = scene->build(tris, EmbreeScene::Quality::scene_default);
        } else if (low_scene) {
            t.total_ms = low_scene->build(tris);
        } else {
            const Bvh bvh = builder->build(tris);
            if (tree) *tree = bvh;
            t = builder->last_timings();
        }
        return t;
    }

    // The scene anchors' last tree, which the primary rays are cast into; null for builders.
    RTCScene embree_tree() const {
        return scene ? scene->scene() : low_scene ? low_scene->scene() : nullptr;
    }
};

std::string csv_valid(const ScaleRow& row) { return row.has_tree ? (row.valid ? "1" : "0") : ""; }

// A ratio or a time of the printed table with its decimals; "-" where there is none.
std::string table_text(const char* fmt, double x) {
    return std::isfinite(x) ? format(fmt, x) : "-";
}
std::string ratio_text(double r) { return table_text("%.3f", r); }
std::string ms_text(double ms) { return table_text("%.2f", ms); }

}  // namespace

std::vector<std::string> default_bench_builders() {
    const std::vector<std::string> known = builder_names();
    std::vector<std::string> builders;
    for (const char* name : {kDeviceBuilder, "binned-cpu", "sweep", "embree", "embree-medium"})
        if (std::find(known.begin(), known.end(), name) != known.end()) builders.push_back(name);
    return builders;
}

std::vector<std::string> scale_contender_names() {
    std::vector<std::string> names = builder_names();
    if (embree_scene_available())
        names.insert(names.end(), {kEmbreeSceneAnchor, kEmbreeSceneLowAnchor});
    return names;
}

std::vector<std::string> default_scale_builders() {
    std::vector<std::string> builders = default_bench_builders();
    if (embree_scene_available())
        builders.insert(builders.end(), {kEmbreeSceneAnchor, kEmbreeSceneLowAnchor});
    return builders;
}

const std::vector<std::string>& scale_csv_columns() {
    static const std::vector<std::string> columns = {"mesh",
                                                     "source",
                                                     "triangles",
                                                     "builder",
                                                     "build_ms_median",
                                                     "build_ms_min",
                                                     "mtris_per_s",
                                                     "ratio_to_embree",
                                                     "ratio_to_embree_scene",
                                                     "sah_cost",
                                                     "sah_over_sweep",
                                                     "device_ms",
                                                     "large_ms",
                                                     "medium_ms",
                                                     "small_ms",
                                                     "levels",
                                                     "launches",
                                                     "valid",
                                                     "device",
                                                     "bytes_moved",
                                                     "bytes_floor_ms",
                                                     "launch_floor_ms",
                                                     "ratio_to_floor",
                                                     "ratio_to_embree_scene_low",
                                                     "cast_ms",
                                                     "cast_rays",
                                                     "layout_ms",
                                                     "frame_ms",
                                                     "frame_over_low",
                                                     "whitted_ms_spp1",
                                                     "whitted_ms_spp4",
                                                     "whitted_ms_spp16",
                                                     "error_reference",
                                                     "hit_mismatch",
                                                     "whitted_rmse_spp4"};
    return columns;
}

std::string error_reference_builder(const std::vector<std::string>& builders) {
    for (const char* name : {"sweep", kDeviceBuilder})
        if (std::find(builders.begin(), builders.end(), name) != builders.end()) return name;
    return "";
}

std::string sized_builtin_spec(const std::string& mesh, int size) {
    // "builtin:" + name has no key list yet when there is no second ':'.
    const bool has_keys = mesh.find(':', std::string("builtin:").size()) != std::string::npos;
    return mesh + (has_keys ? "," : ":") + "n=" + std::to_string(size);
}

namespace {

// The points of the sweep and the meshes the instanced points are made of.
struct ScalePoints {
    std::vector<ScalePoint> points;
    std::vector<std::vector<Triangle>> instanced;
};

// Every point, mesh files loaded first: a bad path fails before minutes of building.
ScalePoints scale_points(const ScaleOptions& o) {
    if (o.mesh.rfind("builtin:", 0) != 0 && !o.sizes.empty())
        throw Error(
            "--mesh: expected a builtin mesh with an n key, e.g. builtin:sphere-field "
            "(got '" +
            o.mesh + "'; mesh files go to --files)");
    std::vector<ScalePoint> points;
    for (const int size : o.sizes) {
        if (size < 1)
            throw Error("--sizes: triangle counts must be >= 1 (got " + std::to_string(size) + ")");
        points.push_back({o.mesh, "procedural", sized_builtin_spec(o.mesh, size), {}});
    }
    for (const std::string& file : o.files) {
        ScalePoint p{file, "file", file, load_triangles(file)};
        if (p.triangles.empty()) throw Error(FileLoc{file}, "no triangles to build over");
        points.push_back(std::move(p));
    }
    // Scenes of real meshes: the instanced files, each size of the sweep once more.
    std::vector<std::vector<Triangle>> instanced;
    std::string instanced_name = "instanced:";
    for (const std::string& file : o.instance_files) {
        instanced.push_back(load_triangles(file));
        if (instanced.back().empty()) throw Error(FileLoc{file}, "no triangles to instance");
        instanced_name +=
            (instanced.size() > 1 ? "+" : "") + std::filesystem::path(file).filename().string();
    }
    if (!instanced.empty())
        for (const int size : o.sizes)
            points.push_back({instanced_name, "instanced", instanced_name, {}, size});
    if (points.empty()) throw Error("nothing to measure: no --sizes and no --files");
    return {std::move(points), std::move(instanced)};
}

// The primary rays reel's cast would shoot at these triangles (renderer/bench/primary_cast.h
// through `reel bench trace`): the framing camera, at the options' cast size and spp.
PrimaryRays anchor_rays(std::span<const Triangle> tris, const ScaleOptions& o) {
    RenderSettings settings;
    settings.width = o.cast_width;
    settings.height = o.cast_height;
    settings.spp = o.cast_spp;
    return primary_rays(
        to_trace_params(framing_camera(tris), settings, 0, static_cast<int>(tris.size())));
}

// A tree's image error against the reference tree's, into its row.
void set_tree_error(ScaleRow& row, const TreeOutputs& tree, const TreeOutputs& reference,
                    const std::string& reference_name) {
    row.error_reference = reference_name;
    row.hit_mismatch = hit_mismatch(tree.prims, reference.prims);
    if (!reference.whitted.rgba.empty())
        row.whitted_rmse_spp4 = rgb_rmse(tree.whitted, reference.whitted);
}

// Each builder's rows at one point: the BVH judged (SAH, validity, traffic and the GPU
// model's prediction), then the timed rounds.
std::vector<ScaleRow> measure_point(ScalePoint& point, const ScaleOptions& o, ClContext* cl,
                                    PrimaryCaster* caster, Tracer* tracer, const GpuSpec* gpu) {
    const std::vector<Triangle>& tris = point.triangles;
    std::vector<Contender> contenders;
    std::vector<ScaleRow> point_rows;
    PrimaryRays rays;  // of the scene anchors' casts, made when the first anchor needs them
    std::optional<ReelFrame> reel_frame;  // of the builders' trees, the same rays
    if (caster) {
        RenderSettings settings;
        settings.width = o.cast_width;
        settings.height = o.cast_height;
        settings.spp = o.cast_spp;
        const Camera camera = framing_camera(tris);
        FrameScene scene;
        if (tracer) scene = mesh_frame_scene(tris, camera);
        scene.camera = camera;
        reel_frame.emplace(*cl, *caster, tracer, upload_triangles(*cl, tris), std::move(scene),
                           settings);
    }
    std::vector<std::string> names;  // the contenders at this point
    for (const std::string& name : o.builders)
        if (name != "sweep" || static_cast<long long>(tris.size()) <= o.sweep_limit)
            names.push_back(name);
    // The tree every builder's first timed tree is set against (its judged, warm-up build),
    // and what its cast and spp-4 trace gave: kept for this point only.
    const std::string reference = reel_frame ? error_reference_builder(names) : "";
    TreeOutputs reference_outputs;
    for (const std::string& name : names) {
        Contender c;
        if (name == kEmbreeSceneAnchor)
            c.scene = std::make_unique<EmbreeScene>();
        else if (name == kEmbreeSceneLowAnchor)
            c.low_scene = std::make_unique<EmbreeDynamicScene>();
        else
            c.builder = make_builder(name, BuildSettings{}, cl);
        ScaleRow row;
        row.point = &point;
        row.triangles = static_cast<int>(tris.size());
        row.builder = name;
        row.has_tree = c.builder != nullptr;
        Bvh bvh;
        c.build(tris, &bvh);  // warm-up (embree-scene-low: its first frame), the BVH we judge
        if (c.embree_tree()) {
            if (rays.count() == 0) rays = anchor_rays(tris, o);
            row.cast_rays = static_cast<long long>(rays.count());
            embree_cast(c.embree_tree(), rays, o.anchor_threads, nullptr);  // Embree's lazy state
        } else if (reel_frame) {
            // Compiles the kernels (JIT); the reference tree's outputs are kept.
            reel_frame->cast_and_trace(bvh, row, false,
                                       name == reference ? &reference_outputs : nullptr);
            row.cast_rays = static_cast<long long>(o.cast_width) * o.cast_height * o.cast_spp;
        }
        contenders.push_back(std::move(c));
        if (row.has_tree) {
            row.sah = sah_cost(bvh, BuildSettings{});
            row.valid = validate(bvh, tris, BuildSettings{}).ok;
        }
        const std::span<const LevelCounters> levels = row.has_tree
                                                          ? contenders.back().builder->last_levels()
                                                          : std::span<const LevelCounters>{};
        if (!levels.empty()) {
            const std::vector<LevelWork> work = level_work(levels);
            const BuildTraffic traffic = estimate_build_traffic(
                static_cast<long long>(tris.size()), static_cast<long long>(bvh.nodes.size()), work,
                BuildSettings{});
            row.bytes = traffic.total_bytes;
            if (gpu)
                row.prediction =
                    predict_gpu_build(*gpu, work, static_cast<long long>(tris.size()),
                                      static_cast<long long>(bvh.nodes.size()), BuildSettings{});
        }
        if (gpu && name == kLbvhBuilder) {  // from the levels the build queued, read once here
            const LbvhBuildPrediction p = predict_lbvh_build(
                *gpu, contenders.back().builder->last_level_nodes(),
                static_cast<long long>(tris.size()), static_cast<long long>(bvh.nodes.size()));
            row.prediction = p.total;
            row.prediction_stages = lbvh_stages_text(p);
        }
        point_rows.push_back(row);
    }
    // Interleaved rounds; in each, a builder's timed build follows an untimed one of its
    // own, so that every builder is timed as a frame loop runs it, its threads awake and
    // its caches its own, not straight after the other builders left it idle for their
    // turns (which cost PoCL's two threads more than TBB's). Each cast follows its timed
    // build, into the tree that build made.
    for (int r = 0; r < o.repeat; ++r) {
        for (std::size_t b = 0; b < contenders.size(); ++b) {
            ScaleRow& row = point_rows[b];
            Bvh tree;
            contenders[b].build(tris, nullptr);
            row.last = contenders[b].build(tris, reel_frame ? &tree : nullptr);
            row.ms.push_back(row.last.total_ms);
            if (const RTCScene scene = contenders[b].embree_tree())
                row.cast_ms.push_back(embree_cast(scene, rays, o.anchor_threads, nullptr));
            else if (reel_frame && r == 0 && !reference.empty()) {
                TreeOutputs outputs;  // the first timed tree's, against the reference's
                reel_frame->cast_and_trace(tree, row, true, &outputs);
                set_tree_error(row, outputs, reference_outputs, reference);
            } else if (reel_frame) {
                reel_frame->cast_and_trace(tree, row, true);
            }
        }
    }
    return point_rows;
}

double median_or_nan(const std::vector<double>& ms) { return ms.empty() ? kNan : median(ms); }

// The median cast of a row; nan where there was none.
double cast_median(const ScaleRow& row) { return median_or_nan(row.cast_ms); }

// A frame's build and primary cast: the medians' sum; nan without a cast.
double frame_ms(const ScaleRow& row) { return median(row.ms) + cast_median(row); }

// One point's rows as lines of the table run_scale_bench prints, each with its ratios to
// sweep, embree and Embree's scene builds at the point, and the scene anchors' casts.
void print_point_rows(const std::vector<ScaleRow>& point_rows, const ScalePoint& point) {
    double sweep_sah = 0, embree_ms = 0, scene_ms = 0, low_ms = 0, low_frame_ms = 0;
    for (const ScaleRow& row : point_rows) {
        if (row.builder == "sweep") sweep_sah = row.sah;
        if (row.builder == "embree") embree_ms = median(row.ms);
        if (row.builder == kEmbreeSceneAnchor) scene_ms = median(row.ms);
        if (row.builder == kEmbreeSceneLowAnchor) {
            low_ms = median(row.ms);
            low_frame_ms = frame_ms(row);
        }
    }
    for (const ScaleRow& row : point_rows) {
        const double ms = median(row.ms);
        std::printf("%10d  %-16s %10.2f %10.2f %9.2f %10.3f %9s %9s %9s %9s %8s %8s %9s %6s  %s\n",
                    row.triangles, row.builder.c_str(), ms,
                    *std::min_element(row.ms.begin(), row.ms.end()), row.triangles / (ms * 1e3),
                    row.sah, ratio_text(sweep_sah > 0 ? row.sah / sweep_sah : kNan).c_str(),
                    ratio_text(embree_ms > 0 ? ms / embree_ms : kNan).c_str(),
                    ratio_text(scene_ms > 0 ? ms / scene_ms : kNan).c_str(),
                    ratio_text(low_ms > 0 ? ms / low_ms : kNan).c_str(),
                    ms_text(cast_median(row)).c_str(),
                    ms_text(median_or_nan(row.layout_ms)).c_str(),
                    ratio_text(low_frame_ms > 0 ? frame_ms(row) / low_frame_ms : kNan).c_str(),
                    row.has_tree ? (row.valid ? "yes" : "NO") : "-", point.mesh.c_str());
    }
}

// With --gpu-model, one line per builder predicted at the point.
void print_point_predictions(const std::vector<ScaleRow>& point_rows, const GpuSpec& gpu) {
    for (const ScaleRow& row : point_rows) {
        if (!row.prediction) continue;
        const GpuBuildPrediction& p = *row.prediction;
        std::printf(
            "%10s  %-16s predicted on %s: %.3f ms (memory %.3f, %d launches %.3f, planning "
            "%.3f, host syncs %.3f, subtrees %.3f)\n",
            "", row.builder.c_str(), gpu.title.c_str(), p.total_ms(), p.memory_ms, p.launches,
            p.launch_ms, p.planning_ms, p.sync_ms, p.subtree_ms);
        if (!row.prediction_stages.empty())
            std::printf("%10s  %-16s %s\n", "", "", row.prediction_stages.c_str());
    }
}

// scale.csv (and gpu_model.csv with a GPU model, and the plot) in o.out, with the device's
// floors for the gpu rows.
void write_scale_outputs(const std::vector<ScaleRow>& rows, const ScaleOptions& o, ClContext* cl,
                         const GpuSpec* gpu, const std::vector<CandidatePoint>& candidates) {
    std::filesystem::create_directories(o.out);
    // The floors of the gpu rows (bandwidth, launch latency), measured now, in this run:
    // machine.csv holds whichever command ran last, scale.csv keeps its own. Without the
    // gpu builder no device is opened, and machine.csv (which `reel bench report` needs)
    // names the CPU only, unless the folder has one already: that one measured a device.
    DeviceLimits limits;
    if (cl)
        limits = write_machine_csv(*cl, o.out);
    else if (!std::filesystem::exists(std::filesystem::path(o.out) / "machine.csv"))
        write_host_machine_csv(o.out);
    CsvTable table(scale_csv_columns());
    // Ratios against embree, Embree's scene builds and sweep on the same point.
    std::map<const ScalePoint*, double> embree_ms, scene_ms, low_ms, low_frame_ms, sweep_sah;
    for (const ScaleRow& row : rows) {
        if (row.builder == "embree") embree_ms[row.point] = median(row.ms);
        if (row.builder == kEmbreeSceneAnchor) scene_ms[row.point] = median(row.ms);
        if (row.builder == kEmbreeSceneLowAnchor) {
            low_ms[row.point] = median(row.ms);
            low_frame_ms[row.point] = frame_ms(row);
        }
        if (row.builder == "sweep") sweep_sah[row.point] = row.sah;
    }
    for (const ScaleRow& row : rows) {
        const double ms = median(row.ms);
        const BuildFloors floors = build_floors(row.bytes, row.last.launches, limits);
        const bool has_floor = row.bytes > 0 && floors.total_ms() > 0;
        const auto e = embree_ms.find(row.point);
        const auto es = scene_ms.find(row.point);
        const auto el = low_ms.find(row.point);
        const auto s = sweep_sah.find(row.point);
        const auto f = low_frame_ms.find(row.point);
        table.add_row(
            {row.point->mesh,
             row.point->source,
             csv_number(row.triangles),
             row.builder,
             csv_number(ms),
             csv_number(*std::min_element(row.ms.begin(), row.ms.end())),
             csv_number(row.triangles / (ms * 1e3)),
             csv_number(e != embree_ms.end() && e->second > 0 ? ms / e->second : kNan),
             csv_number(es != scene_ms.end() && es->second > 0 ? ms / es->second : kNan),
             csv_number(row.sah),
             csv_number(s != sweep_sah.end() && s->second > 0 ? row.sah / s->second : kNan),
             csv_number(row.last.device_ms),
             csv_number(row.last.large_ms),
             csv_number(row.last.medium_ms),
             csv_number(row.last.small_ms),
             csv_number(row.last.levels),
             csv_number(row.last.launches),
             csv_valid(row),
             row.last.on_device ? cl->device_description().name : "host",
             csv_number(row.bytes),
             csv_number(has_floor ? floors.bytes_ms : kNan),
             csv_number(has_floor ? floors.launch_ms : kNan),
             csv_number(has_floor ? ms / floors.total_ms() : kNan),
             csv_number(el != low_ms.end() && el->second > 0 ? ms / el->second : kNan),
             csv_number(cast_median(row)),
             csv_number(row.cast_rays),
             csv_number(median_or_nan(row.layout_ms)),
             csv_number(frame_ms(row)),
             csv_number(f != low_frame_ms.end() && f->second > 0 ? frame_ms(row) / f->second
                                                                 : kNan),
             csv_number(median_or_nan(row.whitted_ms[0])),
             csv_number(median_or_nan(row.whitted_ms[1])),
             csv_number(median_or_nan(row.whitted_ms[2])),
             row.error_reference,
             csv_number(row.hit_mismatch),
             csv_number(row.whitted_rmse_spp4)});
    }
    const std::string path = (std::filesystem::path(o.out) / "scale.csv").string();
    table.write(path);
    std::printf("wrote %s\n", path.c_str());
    if (gpu) {
        CsvTable model(gpu_model_csv_columns());
        for (const ScaleRow& row : rows)
            if (row.prediction)
                model.add_row(gpu_model_csv_row(row.point->spec, 0, row.triangles, *gpu,
                                                *row.prediction, median(row.ms),
                                                cl->device_description().name));
        const std::string model_path = (std::filesystem::path(o.out) / "gpu_model.csv").string();
        model.write(model_path);
        std::printf("wrote %s\n", model_path.c_str());
    }
    if (plot_scale(o.out))
        std::printf("wrote %s\n", (std::filesystem::path(o.out) / "scale.png").c_str());
    // The candidates' points stay beside scale.csv, so that `reel bench report` redraws the
    // front with them; a copy an earlier run left goes, as its scale.csv was replaced.
    const std::filesystem::path kept = path_in(o.out, "candidates.csv");
    std::error_code ignored;
    if (o.candidates.empty())
        std::filesystem::remove(kept, ignored);
    else if (!std::filesystem::equivalent(o.candidates, kept, ignored))
        std::filesystem::copy_file(o.candidates, kept,
                                   std::filesystem::copy_options::overwrite_existing);
    if (plot_scale_frame_error(o.out))
        std::printf("wrote %s\n", path_in(o.out, "scale_frame_error.png").c_str());
    if (plot_scale_front(o.out, candidates))
        std::printf("wrote %s\n", path_in(o.out, "scale_front.png").c_str());
}

}  // namespace

void run_scale_bench(const ScaleOptions& o) {
    // Read first, so that a bad file stops the run before anything is measured or written.
    const std::vector<CandidatePoint> candidates =
        o.candidates.empty() ? std::vector<CandidatePoint>{} : read_candidates(o.candidates);
    ScalePoints sweep = scale_points(o);
    std::vector<ScalePoint>& points = sweep.points;
    const GpuSpec* gpu = o.gpu_model.empty() ? nullptr : &gpu_spec(o.gpu_model);
    std::unique_ptr<ClContext> cl;
    if (std::any_of(o.builders.begin(), o.builders.end(), builder_needs_device))
        cl = std::make_unique<ClContext>(DeviceRequest(parse_device_type(o.device), o.platform));
    if (cl && !cl->warning().empty()) std::fprintf(stderr, "warning: %s\n", cl->warning().c_str());
    // With a device open, every builder's tree is also cast (ReelFrame).
    std::unique_ptr<PrimaryCaster> caster = cl ? std::make_unique<PrimaryCaster>(*cl) : nullptr;
    if (o.whitted && !cl)
        throw Error(
            "--whitted: the Whitted traces run on the device, and no device builder "
            "is among --builders");
    std::unique_ptr<Tracer> tracer = o.whitted ? std::make_unique<Tracer>(*cl) : nullptr;
    std::vector<ScaleRow> rows;
    std::printf("%10s  %-16s %10s %10s %9s %10s %9s %9s %9s %9s %8s %8s %9s %6s  %s\n", "triangles",
                "builder", "build_ms", "min_ms", "Mtris/s", "sah_cost", "sah/sweep", "t/embree",
                "t/scene", "t/low", "cast_ms", "layout", "frame/low", "valid", "mesh");
    for (ScalePoint& point : points) {
        if (point.source == "procedural") point.triangles = load_triangles(point.spec);
        if (point.source == "instanced")
            point.triangles = instanced_mesh_scene(sweep.instanced, point.size);
        const std::vector<ScaleRow> point_rows =
            measure_point(point, o, cl.get(), caster.get(), tracer.get(), gpu);
        print_point_rows(point_rows, point);
        if (gpu) print_point_predictions(point_rows, *gpu);
        rows.insert(rows.end(), point_rows.begin(), point_rows.end());
        std::fflush(stdout);
        if (point.source != "file") point.triangles = {};  // the next size is larger
    }
    if (!o.out.empty()) write_scale_outputs(rows, o, cl.get(), gpu, candidates);
    for (const ScaleRow& row : rows)
        if (row.has_tree && !row.valid)
            throw Error("the " + row.builder + " BVH over " + row.point->spec + " (" +
                        std::to_string(row.triangles) + " triangles) is invalid");
}

}  // namespace reel
