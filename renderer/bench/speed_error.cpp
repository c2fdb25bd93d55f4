#include "renderer/bench/speed_error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "bvh/builder.h"
#include "bvh/tree_stats.h"
#include "renderer/bench/bytes_model.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/device_upload.h"
#include "renderer/bench/image_error.h"
#include "renderer/bench/pareto.h"
#include "renderer/plot/csv_table.h"
#include "renderer/plot/plot.h"
#include "renderer/trace/reference_tracer.h"
#include "renderer/util/median.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

Camera camera_of(const FrameScene& scene) {
    return scene.camera ? *scene.camera : framing_camera(scene.triangles);
}

// The counted work of a frame's rays through a tree, per ray: wide-node fetches, triangle
// tests, and both weighed as the SAH weighs them (K_T, K_I). Counts do not move between runs.
struct WorkPerRay {
    double node_visits = 0, triangle_tests = 0, work = 0;
};

WorkPerRay work_per_ray(const TraceStats& s, const BuildSettings& b) {
    WorkPerRay w;
    if (s.rays() == 0) return w;
    const double rays = static_cast<double>(s.rays());
    w.node_visits = static_cast<double>(s.node_visits) / rays;
    w.triangle_tests = static_cast<double>(s.triangle_tests) / rays;
    w.work = b.k_traversal * w.node_visits + b.k_intersect * w.triangle_tests;
    return w;
}

void bvh_part(const SpeedErrorOptions& o, ClContext& cl, Tracer& tracer) {
    const FrameScene scene = open_sequence_warning_on_stderr(o.bvh_scene)->evaluate(0.0);
    const int n = static_cast<int>(scene.triangles.size());
    const Camera camera = camera_of(scene);
    const DeviceTriangles input = upload_triangles(cl, scene.triangles);
    const cl::Buffer& tris = input.buffer;
    RenderSettings render;
    render.width = o.bvh_width;
    render.height = o.bvh_height;
    render.spp = 1;
    std::printf("# BVH settings on %s (%d triangles), trace %dx%d spp 1\n", o.bvh_scene.c_str(), n,
                render.width, render.height);
    std::map<int, double> sweep_sah;
    for (const int leaf : o.leaf_sizes) {
        BuildSettings s;
        s.leaf_size = leaf;
        sweep_sah[leaf] = sah_cost(make_builder("sweep", s)->build(scene.triangles), s);
    }
    struct Row {
        int bins, leaf;
        double build_ms, sah, trace_ms;
        double build_bytes;  // bytes model (renderer/bench/bytes_model.h)
        WorkPerRay counted;
    };
    Tracer counter(cl);  // the counting variant, kept apart from the timed renders
    counter.set_work_counting(true);
    std::vector<Row> rows;
    for (const int bins : o.bins) {
        for (const int leaf : o.leaf_sizes) {
            BuildSettings s;
            s.bins = bins;
            s.top_bins = bins;
            s.leaf_size = leaf;
            s.max_leaf_size = std::max(s.max_leaf_size, leaf);
            const auto builder = make_device_builder(kDeviceBuilder, s, cl);
            DeviceBvh bvh = builder->build(input);  // warm-up (JIT)
            std::vector<double> build_ms, trace_ms;
            TraceStats stats;
            tracer.render(scene, tris, bvh, camera, render, &stats);  // warm-up
            for (int r = 0; r < o.repeat; ++r) {
                bvh = builder->build(input);
                build_ms.push_back(builder->last_timings().total_ms);
                tracer.render(scene, tris, bvh, camera, render, &stats);
                trace_ms.push_back(stats.trace_ms);
            }
            const TreeStats tree = builder->last_tree_stats();
            const double bytes =
                estimate_build_traffic(n, tree.nodes, level_work(builder->last_levels()), s)
                    .total_bytes;
            TraceStats counted;
            counter.render(scene, tris, bvh, camera, render, &counted);
            rows.push_back({bins, leaf, median(build_ms), tree.sah_cost, median(trace_ms), bytes,
                            work_per_ray(counted, s)});
            const Row& r = rows.back();
            std::printf(
                "  bins %2d leaf %d: build %8.2f ms %7.1f MB  sah %9.3f (%+.2f%%)  trace %8.2f ms"
                "  %.2f nodes + %.2f tris per ray\n",
                bins, leaf, r.build_ms, r.build_bytes / 1e6, r.sah,
                100 * (r.sah / sweep_sah[leaf] - 1), r.trace_ms, r.counted.node_visits,
                r.counted.triangle_tests);
            std::fflush(stdout);
        }
    }
    std::vector<std::vector<double>> points;
    for (const Row& r : rows)
        points.push_back({r.build_ms, r.sah / sweep_sah[r.leaf] - 1, r.trace_ms});
    const std::vector<bool> front = pareto_front(points);
    // The same trade-off in counted work: build bytes against trace work per ray, a front that
    // is the same on every run, where the timed one moves with the machine's noise. The SAH
    // excess is left out: it predicts the trace work, which is counted here.
    std::vector<std::vector<double>> counted_points;
    for (const Row& r : rows) counted_points.push_back({r.build_bytes, r.counted.work});
    const std::vector<bool> counted_front = pareto_front(counted_points);
    CsvTable t(speed_error_bvh_columns());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        t.add_row({o.bvh_scene, csv_number(n), csv_number(r.bins), csv_number(r.leaf),
                   csv_number(r.build_ms), csv_number(r.sah), csv_number(sweep_sah[r.leaf]),
                   csv_number(r.sah / sweep_sah[r.leaf] - 1), csv_number(r.trace_ms),
                   csv_number(r.build_ms + r.trace_ms), front[i] ? "1" : "0",
                   csv_number(r.build_bytes), csv_number(r.counted.node_visits),
                   csv_number(r.counted.triangle_tests), csv_number(r.counted.work),
                   counted_front[i] ? "1" : "0"});
    }
    t.write(path_in(o.out, "speed_error_bvh.csv"));
}

constexpr int kRmseDigits = 3;  // the image Pareto front compares RMSE at this precision

void image_part(const SpeedErrorOptions& o, ClContext& cl, Tracer& tracer) {
    const FrameScene scene =
        open_sequence_warning_on_stderr(o.image_scene)->evaluate(o.image_time_s);
    const int n = static_cast<int>(scene.triangles.size());
    const Camera camera = camera_of(scene);
    RenderSettings render;
    render.width = o.image_width;
    render.height = o.image_height;
    std::printf("# image error on %s at t=%g s (%d triangles), %dx%d, reference: double, spp %d\n",
                o.image_scene.c_str(), o.image_time_s, n, render.width, render.height,
                o.reference_spp);
    std::fflush(stdout);
    render.spp = o.reference_spp;
    auto start = std::chrono::steady_clock::now();
    const Image reference = render_reference(scene, camera, render);
    const double reference_ms = ms_since(start);

    const DeviceTriangles input = upload_triangles(cl, scene.triangles);
    const cl::Buffer& tris = input.buffer;
    const auto builder = make_device_builder(kDeviceBuilder, BuildSettings{}, cl);
    builder->build(input);  // warm-up (JIT)
    struct Row {
        std::string tracer;
        int spp;
        double frame_ms;
        ImageDifference error;
    };
    std::vector<Row> rows;
    for (const int spp : o.spp) {
        render.spp = spp;
        std::vector<double> frame_ms;
        Image image;
        TraceStats stats;
        DeviceBvh bvh = builder->build(input);
        tracer.render(scene, tris, bvh, camera, render, &stats);  // warm-up (JIT)
        for (int r = 0; r < o.repeat; ++r) {
            bvh = builder->build(input);
            const double build_ms = builder->last_timings().total_ms;
            image = tracer.render(scene, tris, bvh, camera, render, &stats);
            frame_ms.push_back(build_ms + stats.trace_ms);
        }
        rows.push_back({"device-float", spp, median(frame_ms), compare_images(image, reference)});
    }
    for (const int spp : o.spp) {
        render.spp = spp;
        if (spp == o.reference_spp) {
            rows.push_back(
                {"reference-double", spp, reference_ms, compare_images(reference, reference)});
            continue;
        }
        start = std::chrono::steady_clock::now();
        const Image image = render_reference(scene, camera, render);
        rows.push_back(
            {"reference-double", spp, ms_since(start), compare_images(image, reference)});
    }
    std::vector<std::vector<double>> points;
    // The reference against itself is the target, not a contender. RMSE is compared at 3
    // significant digits: below that, float against double drowns in the sampling noise of
    // the same spp, and a tracer 3x slower for a 1e-6 lower RMSE is no trade-off.
    for (const Row& r : rows)
        points.push_back(
            {r.frame_ms, r.error.rmse > 0 ? round_significant(r.error.rmse, kRmseDigits) : NAN});
    const std::vector<bool> front = pareto_front(points);
    CsvTable t(speed_error_image_columns());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        t.add_row({o.image_scene, csv_number(n), csv_number(render.width),
                   csv_number(render.height), r.tracer, csv_number(r.spp), csv_number(r.frame_ms),
                   csv_number(r.error.rmse), csv_number(r.error.psnr), csv_number(r.error.max_abs),
                   csv_number(r.error.mean_abs), front[i] ? "1" : "0"});
        std::printf("  %-16s spp %2d: %9.2f ms  rmse %.5f  psnr %6.2f dB  max %.4f%s\n",
                    r.tracer.c_str(), r.spp, r.frame_ms, r.error.rmse, r.error.psnr,
                    r.error.max_abs, front[i] ? "  (Pareto)" : "");
    }
    t.write(path_in(o.out, "speed_error_image.csv"));
}

}  // namespace

const std::vector<std::string>& speed_error_bvh_columns() {
    static const std::vector<std::string> columns = {"scene",
                                                     "triangles",
                                                     "bins",
                                                     "leaf_size",
                                                     "build_ms",
                                                     "sah_cost",
                                                     "sweep_sah",
                                                     "sah_excess",
                                                     "trace_ms",
                                                     "frame_ms",
                                                     "pareto",
                                                     "build_bytes",
                                                     "node_visits_per_ray",
                                                     "triangle_tests_per_ray",
                                                     "trace_work_per_ray",
                                                     "pareto_counted"};
    return columns;
}

const std::vector<std::string>& speed_error_image_columns() {
    static const std::vector<std::string> columns = {
        "scene",    "triangles", "width",   "height",    "tracer",     "spp",
        "frame_ms", "rmse",      "psnr_db", "max_error", "mean_error", "pareto"};
    return columns;
}

void run_speed_error_bench(const SpeedErrorOptions& o) {
    ClContext cl(DeviceRequest(parse_device_type(o.device), o.platform));
    if (!cl.warning().empty()) std::fprintf(stderr, "warning: %s\n", cl.warning().c_str());
    std::filesystem::create_directories(o.out);
    write_machine_csv(cl, o.out);
    Tracer tracer(cl);
    bvh_part(o, cl, tracer);
    image_part(o, cl, tracer);
    std::printf("wrote %s, %s\n", path_in(o.out, "speed_error_bvh.csv").c_str(),
                path_in(o.out, "speed_error_image.csv").c_str());
    if (plot_speed_error(o.out))
        std::printf("wrote %s, %s\n", path_in(o.out, "speed_error_bvh.png").c_str(),
                    path_in(o.out, "speed_error_image.png").c_str());
}

bool plot_speed_error(const std::string& dir) {
    bool drawn = true;
    if (std::filesystem::exists(path_in(dir, "speed_error_bvh.csv"))) {
        const CsvTable t = CsvTable::read(path_in(dir, "speed_error_bvh.csv"));
        PlotSpec spec;
        spec.title = "BVH settings: trace ms against build ms (label: bins/leaf)";
        spec.x_label = "build ms";
        spec.y_label = "trace ms";
        std::map<std::string, PlotSeries> by_bins;
        PlotSeries front{"Pareto front", {}, "points pointtype 6 pointsize 3"};
        for (std::size_t r = 0; r < t.row_count(); ++r) {
            PlotSeries& s = by_bins["bins " + t.cell(r, "bins")];
            s.title = "bins " + t.cell(r, "bins") + " (leaf 1..8)";
            const std::pair<double, double> p{t.number(r, "build_ms"), t.number(r, "trace_ms")};
            s.points.push_back(p);
            if (t.cell(r, "pareto") == "1") front.points.push_back(p);
        }
        for (auto& [name, s] : by_bins) spec.series.push_back(std::move(s));
        spec.series.push_back(std::move(front));
        drawn = draw_plot(spec, path_in(dir, "speed_error_bvh.png")) && drawn;
    }
    if (std::filesystem::exists(path_in(dir, "speed_error_image.csv"))) {
        const CsvTable t = CsvTable::read(path_in(dir, "speed_error_image.csv"));
        PlotSpec spec;
        spec.title = "image error against frame time (RMSE vs the double reference)";
        spec.x_label = "frame ms";
        spec.y_label = "RMSE";
        spec.log_x = spec.log_y = true;
        std::map<std::string, PlotSeries> by_tracer;
        PlotSeries front{"Pareto front", {}, "points pointtype 6 pointsize 3"};
        for (std::size_t r = 0; r < t.row_count(); ++r) {
            const double rmse = t.number(r, "rmse");
            if (!(rmse > 0)) continue;  // the reference itself
            PlotSeries& s = by_tracer[t.cell(r, "tracer")];
            s.title = t.cell(r, "tracer") + " (spp 1,4,16,64)";
            const std::pair<double, double> p{t.number(r, "frame_ms"), rmse};
            s.points.push_back(p);
            if (t.cell(r, "pareto") == "1") front.points.push_back(p);
        }
        for (auto& [name, s] : by_tracer) spec.series.push_back(std::move(s));
        spec.series.push_back(std::move(front));
        drawn = draw_plot(spec, path_in(dir, "speed_error_image.png")) && drawn;
    }
    return drawn;
}

}  // namespace reel
