#include "renderer/bench/trace_bench.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "bvh/builder.h"
#include "bvh/tree_stats.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/device_upload.h"
#include "renderer/bench/embree_anchor.h"
#include "renderer/bench/primary_cast.h"
#include "renderer/plot/plot.h"
#include "renderer/trace/scene_upload.h"
#include "renderer/trace/tracer.h"
#include "renderer/util/median.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct Config {
    const char* name;
    bool lights;
    bool full_depth;
};
constexpr Config kConfigs[] = {
    {"primary", false, false}, {"shadow", true, false}, {"full", true, true}};

struct Run {
    std::string builder;
    int config = 0;  // into kConfigs
    std::vector<double> ms, layout_ms;
    TraceStats stats;
    double hits = 0;  // primary samples that hit (from alpha)
};

struct BuiltTree {
    std::string builder;
    std::unique_ptr<DeviceBuilder> owner;  // holds bvh's buffers while the runs interleave
    DeviceBvh bvh;
    double build_ms = 0, sah = 0;
};

}  // namespace

const std::vector<std::string>& trace_csv_columns() {
    static const std::vector<std::string> columns = {"scene",
                                                     "triangles",
                                                     "width",
                                                     "height",
                                                     "spp",
                                                     "primary_mrays",
                                                     "shadow_mrays",
                                                     "secondary_mrays",
                                                     "full_mrays",
                                                     "primary_rays",
                                                     "shadow_rays",
                                                     "secondary_rays",
                                                     "anchor_build_ms",
                                                     "anchor_trace_ms",
                                                     "anchor_mrays",
                                                     "reel_over_anchor",
                                                     "hit_agreement",
                                                     "anchor_threads",
                                                     "layout_ms",
                                                     "reel_over_anchor_no_layout",
                                                     "cast_mrays",
                                                     "cast_over_anchor",
                                                     "cast_over_anchor_no_layout",
                                                     "cast_agreement",
                                                     "device"};
    return columns;
}

const std::vector<std::string>& trace_builders_csv_columns() {
    static const std::vector<std::string> columns = {
        "scene",    "triangles",    "builder",      "build_ms",    "sah_cost",       "config",
        "trace_ms", "trace_ms_min", "primary_rays", "shadow_rays", "secondary_rays", "mrays_per_s"};
    return columns;
}

RayRates derive_ray_rates(double t_p, double t_s, double t_f, long long primary, long long shadow_s,
                          long long shadow_f, long long secondary_f) {
    RayRates r;
    r.primary = t_p > 0 && primary > 0 ? primary / (t_p * 1e3) : kNan;
    const double dt_shadow = t_s - t_p;
    r.shadow = shadow_s > 0 && dt_shadow > 0 ? shadow_s / (dt_shadow * 1e3) : kNan;
    if (secondary_f <= 0) {
        r.secondary = kNan;
        return r;
    }
    double extra_shadow_ms = 0;
    if (shadow_f > shadow_s) {
        if (std::isnan(r.shadow)) {
            r.secondary = kNan;
            return r;
        }
        extra_shadow_ms = (shadow_f - shadow_s) / (r.shadow * 1e3);
    }
    const double dt_secondary = t_f - t_s - extra_shadow_ms;
    r.secondary = dt_secondary > 0 ? secondary_f / (dt_secondary * 1e3) : kNan;
    return r;
}

namespace {

// Each builder's tree of the same frame, in device buffers the tracer reads alike.
std::vector<BuiltTree> build_trees(const std::vector<std::string>& builders,
                                   const DeviceTriangles& input, ClContext& cl) {
    std::vector<BuiltTree> trees;
    for (const std::string& name : builders) {
        BuiltTree t;
        t.builder = name;
        t.owner = make_device_builder(name, BuildSettings{}, cl);
        t.bvh = t.owner->build(input);
        if (t.owner->last_timings().on_device)
            t.bvh = t.owner->build(input);  // the first build compiled the kernels (JIT)
        t.build_ms = t.owner->last_timings().total_ms;
        t.sah = t.owner->last_tree_stats().sah_cost;
        trees.push_back(std::move(t));
    }
    return trees;
}

// One scene's timings: every run (builder x config), and the anchor's and the cast's passes
// interleaved with them.
struct SceneTimings {
    std::vector<Run> runs;
    std::unique_ptr<EmbreeAnchor> anchor;
    PrimaryRays anchor_rays;
    std::vector<double> anchor_ms;
    long long anchor_hits = 0;
    std::vector<double> cast_ms, cast_layout_ms;
    double cast_agreement = kNan;  // of the cast's and Embree's hits, ray by ray
};

SceneTimings time_scene(FrameScene& scene, const Camera& camera, const cl::Buffer& tris,
                        const std::vector<BuiltTree>& trees, const TraceBenchOptions& o,
                        Tracer& tracer, PrimaryCaster& caster) {
    const int n = static_cast<int>(scene.triangles.size());
    SceneTimings timings;
    std::vector<Run>& runs = timings.runs;
    std::unique_ptr<EmbreeAnchor>& anchor = timings.anchor;
    PrimaryRays& anchor_rays = timings.anchor_rays;
    std::vector<double>& anchor_ms = timings.anchor_ms;
    long long& anchor_hits = timings.anchor_hits;
    std::vector<double>& cast_ms = timings.cast_ms;
    std::vector<double>& cast_layout_ms = timings.cast_layout_ms;
    double& cast_agreement = timings.cast_agreement;
    const std::vector<Light> lights = scene.lights;
    for (const BuiltTree& t : trees)
        for (int c = 0; c < 3; ++c)
            if (t.builder == kDeviceBuilder || c != 1)
                runs.push_back({t.builder, c, {}, {}, {}, 0});
    auto trace_once = [&](Run& run, bool timed) {
        const Config& c = kConfigs[run.config];
        RenderSettings settings;
        settings.width = o.width;
        settings.height = o.height;
        settings.spp = o.spp;
        settings.max_depth = c.full_depth ? o.max_depth : 0;
        if (c.lights)
            scene.lights = lights;
        else
            scene.lights.clear();
        const BuiltTree& tree = *std::find_if(
            trees.begin(), trees.end(), [&](const auto& t) { return t.builder == run.builder; });
        TraceStats stats;
        const Image image = tracer.render(scene, tris, tree.bvh, camera, settings, &stats);
        if (!timed) return;
        run.ms.push_back(stats.trace_ms);
        run.layout_ms.push_back(stats.layout_ms);
        run.stats = stats;
        double alpha = 0;
        for (std::size_t p = 3; p < image.rgba.size(); p += 4) alpha += image.rgba[p];
        run.hits = alpha * o.spp;
    };
    // The anchor's passes are interleaved with the runs, one per repetition, so that each
    // repetition's reel/embree ratio compares neighbours in time (see trace_bench.h).
    const auto gpu_it = std::find_if(
        trees.begin(), trees.end(), [](const BuiltTree& t) { return t.builder == kDeviceBuilder; });
    const BuiltTree* gpu_tree = gpu_it == trees.end() ? nullptr : &*gpu_it;
    RenderSettings primary_settings;  // the primary rays of the anchor and the cast
    primary_settings.width = o.width;
    primary_settings.height = o.height;
    primary_settings.spp = o.spp;
    // The gpu tree's primary rays cast without shading (renderer/bench/primary_cast.h): the
    // like-for-like comparison with rtcIntersect1, timed in the same repetitions.
    auto cast_once = [&](bool timed) {
        PrimaryHits h = caster.cast(tris, gpu_tree->bvh, camera, primary_settings);
        if (timed) {
            cast_ms.push_back(h.cast_ms);
            cast_layout_ms.push_back(h.layout_ms);
        }
        return h;
    };
    if (gpu_tree && embree_anchor_available()) {
        anchor_rays = primary_rays(to_trace_params(camera, primary_settings, 0, n));
        anchor = std::make_unique<EmbreeAnchor>(scene.triangles, o.anchor_threads);
    }
    for (Run& run : runs) trace_once(run, false);  // compile each feature set once
    // Untimed passes: compile and warm caches and Embree's lazy state, and compare the
    // hits of the cast and of Embree ray by ray.
    if (gpu_tree) {
        const PrimaryHits h = cast_once(false);
        if (anchor) {
            std::vector<int> embree_prims;
            anchor->trace(anchor_rays, nullptr, &embree_prims);
            std::size_t same = 0;
            for (std::size_t r = 0; r < h.prims.size(); ++r)
                same += h.prims[r] == embree_prims.at(r);
            cast_agreement = h.prims.empty() ? kNan : static_cast<double>(same) / h.prims.size();
        }
    }
    for (int r = 0; r < o.repeat; ++r)
        for (Run& run : runs) {
            trace_once(run, true);
            // Right after the run it is compared with: the gpu tree's primary rays, then
            // the same rays cast without shading.
            if (run.builder == kDeviceBuilder && run.config == 0) {
                cast_once(true);
                if (anchor) anchor_ms.push_back(anchor->trace(anchor_rays, &anchor_hits));
            }
        }
    scene.lights = lights;
    return timings;
}

// builders_table's rows of one scene, each printed too; the gpu tree's three runs by config
// (null where there is no gpu tree).
std::array<const Run*, 3> add_builder_rows(CsvTable& builders_table, const std::string& spec,
                                           const std::vector<Run>& runs,
                                           const std::vector<BuiltTree>& trees, int n) {
    std::array<const Run*, 3> gpu_runs = {nullptr, nullptr, nullptr};
    for (const Run& run : runs) {
        const BuiltTree& tree = *std::find_if(
            trees.begin(), trees.end(), [&](const auto& t) { return t.builder == run.builder; });
        const double ms = median(run.ms);
        builders_table.add_row({spec, csv_number(n), run.builder, csv_number(tree.build_ms),
                                csv_number(tree.sah), kConfigs[run.config].name, csv_number(ms),
                                csv_number(*std::min_element(run.ms.begin(), run.ms.end())),
                                csv_number(run.stats.primary_rays),
                                csv_number(run.stats.shadow_rays),
                                csv_number(run.stats.secondary_rays),
                                csv_number(ms > 0 ? run.stats.rays() / (ms * 1e3) : kNan)});
        std::printf(
            "  %-13s %-8s build %9.2f ms  sah %9.3f  trace %9.2f ms (layout %6.2f)  "
            "%7.2f Mrays/s\n",
            run.builder.c_str(), kConfigs[run.config].name, tree.build_ms, tree.sah, ms,
            median(run.layout_ms), ms > 0 ? run.stats.rays() / (ms * 1e3) : 0.0);
        if (run.builder == kDeviceBuilder) gpu_runs[run.config] = &run;
    }
    return gpu_runs;
}

// trace.csv's row of one scene, from the gpu tree's runs and the anchor's and the cast's
// timings, printed too.
void add_ray_row(CsvTable& rays_table, const std::string& spec, int n, const TraceBenchOptions& o,
                 const std::array<const Run*, 3>& gpu_runs, const SceneTimings& timings,
                 const std::string& device_name) {
    const std::unique_ptr<EmbreeAnchor>& anchor = timings.anchor;
    const PrimaryRays& anchor_rays = timings.anchor_rays;
    const std::vector<double>& anchor_ms = timings.anchor_ms;
    const long long anchor_hits = timings.anchor_hits;
    const std::vector<double>& cast_ms = timings.cast_ms;
    const std::vector<double>& cast_layout_ms = timings.cast_layout_ms;
    const double cast_agreement = timings.cast_agreement;
    const TraceStats& sp = gpu_runs[0]->stats;
    const TraceStats& ss = gpu_runs[1]->stats;
    const TraceStats& sf = gpu_runs[2]->stats;
    const double tp = median(gpu_runs[0]->ms), ts = median(gpu_runs[1]->ms),
                 tf = median(gpu_runs[2]->ms);
    const RayRates rates = derive_ray_rates(tp, ts, tf, sp.primary_rays, ss.shadow_rays,
                                            sf.shadow_rays, sf.secondary_rays);
    const double layout_ms = median(gpu_runs[0]->layout_ms);
    double anchor_trace_ms = kNan, anchor_mrays = kNan, ratio = kNan, agreement = kNan;
    double ratio_no_layout = kNan;
    double cast_ratio = kNan, cast_ratio_no_layout = kNan;
    const double cast_rays = static_cast<double>(sp.primary_rays);
    const double cast_mrays = cast_rays / (median(cast_ms) * 1e3);
    if (anchor) {
        anchor_trace_ms = median(anchor_ms);
        anchor_mrays = static_cast<double>(anchor_rays.count()) / (anchor_trace_ms * 1e3);
        // Primary rate over anchor rate, per repetition; with and without the layout
        // conversion, which is per BVH like Embree's rtcCommitScene (not timed there).
        std::vector<double> ratios, ratios_no_layout;
        const double rays = static_cast<double>(anchor_rays.count());
        for (int r = 0; r < o.repeat; ++r) {
            const double primary = static_cast<double>(sp.primary_rays);
            ratios.push_back(primary / gpu_runs[0]->ms[r] / (rays / anchor_ms[r]));
            ratios_no_layout.push_back(primary / (gpu_runs[0]->ms[r] - gpu_runs[0]->layout_ms[r]) /
                                       (rays / anchor_ms[r]));
        }
        ratio = median(ratios);
        ratio_no_layout = median(ratios_no_layout);
        std::vector<double> cast_ratios, cast_ratios_no_layout;
        for (int r = 0; r < o.repeat; ++r) {
            const double embree_rate = rays / anchor_ms[r];
            cast_ratios.push_back(cast_rays / cast_ms[r] / embree_rate);
            cast_ratios_no_layout.push_back(cast_rays / (cast_ms[r] - cast_layout_ms[r]) /
                                            embree_rate);
        }
        cast_ratio = median(cast_ratios);
        cast_ratio_no_layout = median(cast_ratios_no_layout);
        agreement = anchor_hits > 0 ? gpu_runs[0]->hits / anchor_hits : kNan;
    }
    rays_table.add_row({spec,
                        csv_number(n),
                        csv_number(o.width),
                        csv_number(o.height),
                        csv_number(o.spp),
                        csv_number(rates.primary),
                        csv_number(rates.shadow),
                        csv_number(rates.secondary),
                        csv_number(sf.rays() / (tf * 1e3)),
                        csv_number(sf.primary_rays),
                        csv_number(sf.shadow_rays),
                        csv_number(sf.secondary_rays),
                        csv_number(anchor ? anchor->build_ms() : kNan),
                        csv_number(anchor_trace_ms),
                        csv_number(anchor_mrays),
                        csv_number(ratio),
                        csv_number(agreement),
                        csv_number(o.anchor_threads),
                        csv_number(layout_ms),
                        csv_number(ratio_no_layout),
                        csv_number(cast_mrays),
                        csv_number(cast_ratio),
                        csv_number(cast_ratio_no_layout),
                        csv_number(cast_agreement),
                        device_name});
    std::printf(
        "  Mrays/s: primary %.2f, shadow %.2f, secondary %.2f; embree rtcIntersect1 "
        "(%d threads) %.2f; reel/embree %.3f (%.3f without the layout's %.2f ms)\n",
        rates.primary, rates.shadow, rates.secondary, o.anchor_threads, anchor_mrays, ratio,
        ratio_no_layout, layout_ms);
    std::printf(
        "  cast (closest hit only) %.2f Mrays/s; cast/embree %.3f (%.3f without the "
        "layout); same triangle as embree for %.4f of the rays\n",
        cast_mrays, cast_ratio, cast_ratio_no_layout, cast_agreement);
    std::fflush(stdout);
}

}  // namespace

void run_trace_bench(const TraceBenchOptions& o) {
    ClContext cl(DeviceRequest(parse_device_type(o.device), o.platform));
    if (!cl.warning().empty()) std::fprintf(stderr, "warning: %s\n", cl.warning().c_str());
    std::filesystem::create_directories(o.out);
    write_machine_csv(cl, o.out);
    CsvTable rays_table(trace_csv_columns()), builders_table(trace_builders_csv_columns());
    Tracer tracer(cl);
    PrimaryCaster caster(cl);
    const std::string device_name = cl.device_description().name;

    for (const std::string& spec : o.scenes) {
        FrameScene scene = open_sequence_warning_on_stderr(spec)->evaluate(0.0);
        const int n = static_cast<int>(scene.triangles.size());
        const Camera camera = scene.camera ? *scene.camera : framing_camera(scene.triangles);
        const DeviceTriangles input = upload_triangles(cl, scene.triangles);
        const cl::Buffer& tris = input.buffer;
        std::printf("# %s: %d triangles, %dx%d, spp %d\n", spec.c_str(), n, o.width, o.height,
                    o.spp);
        std::fflush(stdout);
        const std::vector<BuiltTree> trees = build_trees(o.builders, input, cl);
        const SceneTimings timings = time_scene(scene, camera, tris, trees, o, tracer, caster);
        const std::array<const Run*, 3> gpu_runs =
            add_builder_rows(builders_table, spec, timings.runs, trees, n);
        if (!gpu_runs[0]) continue;  // the ray-kind split is measured on the gpu builder's tree
        add_ray_row(rays_table, spec, n, o, gpu_runs, timings, device_name);
    }
    rays_table.write(path_in(o.out, "trace.csv"));
    builders_table.write(path_in(o.out, "trace_builders.csv"));
    std::printf("wrote %s, %s\n", path_in(o.out, "trace.csv").c_str(),
                path_in(o.out, "trace_builders.csv").c_str());
    if (plot_trace(o.out)) std::printf("wrote %s\n", path_in(o.out, "trace.png").c_str());
}

bool plot_trace(const std::string& dir) {
    const CsvTable t = CsvTable::read(path_in(dir, "trace.csv"));
    PlotSpec spec;
    spec.title = "trace throughput by ray kind (x: triangles)";
    spec.x_label = "triangles";
    spec.y_label = "Mrays/s";
    spec.log_x = true;
    const char* columns[] = {"primary_mrays", "shadow_mrays", "secondary_mrays", "anchor_mrays"};
    for (const char* column : columns) {
        PlotSeries s;
        s.title = std::string(column) == "anchor_mrays" ? "embree rtcIntersect1 (primary)"
                                                        : std::string(column);
        s.style = "points pointsize 2";
        for (std::size_t r = 0; r < t.row_count(); ++r) {
            const double y = t.number(r, column);
            if (std::isfinite(y)) s.points.emplace_back(t.number(r, "triangles"), y);
        }
        spec.series.push_back(std::move(s));
    }
    return draw_plot(spec, path_in(dir, "trace.png"));
}

}  // namespace reel
