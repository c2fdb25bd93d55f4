#include "renderer/bench/build_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "bvh/builder.h"
#include "bvh/tree_stats.h"
#include "kernels/host/error.h"
#include "renderer/bench/bytes_model.h"
#include "renderer/bench/device_upload.h"
#include "renderer/bench/gpu_time_model.h"
#include "renderer/plot/plot.h"
#include "renderer/util/median.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

// "A", "A-B" or "A-B:step" (inclusive), as `reel render --frames`; "" = every frame of the
// scene: round(duration * fps) frames from 0, at least one.
std::vector<int> frame_list(const BuildBenchOptions& o, double duration_s) {
    static const std::regex re(R"(^(\d{1,7})(?:-(\d{1,7}))?(?::(\d{1,7}))?$)");
    int start = 0, end = 0, step = 1;
    if (o.frames.empty()) {
        end = std::max(1, static_cast<int>(std::lround(duration_s * o.fps))) - 1;
    } else {
        std::smatch m;
        if (!std::regex_match(o.frames, m, re))
            throw Error("--frames: expected A-B[:step] with frame numbers A <= B (got '" +
                        o.frames + "')");
        start = std::stoi(m[1]);
        end = m[2].matched ? std::stoi(m[2]) : start;
        step = m[3].matched ? std::stoi(m[3]) : 1;
        if (end < start || step < 1)
            throw Error("--frames: expected A-B[:step] with A <= B and step >= 1 (got '" +
                        o.frames + "')");
    }
    std::vector<int> frames;
    for (int f = start; f <= end; f += step) frames.push_back(f);
    return frames;
}

}  // namespace

const std::vector<std::string>& build_csv_columns() {
    static const std::vector<std::string> columns = {
        "frame",           "time_s",           "triangles",      "build_ms",  "build_ms_min",
        "device_ms",       "host_overhead_ms", "large_ms",       "medium_ms", "small_ms",
        "bin_ms",          "split_ms",         "partition_ms",   "other_ms",  "launches",
        "levels",          "bytes_moved",      "sah_cost",       "nodes",     "bytes_floor_ms",
        "launch_floor_ms", "floor_ms",         "ratio_to_floor", "device"};
    return columns;
}

const std::vector<std::string>& build_levels_csv_columns() {
    static const std::vector<std::string> columns = {
        "frame",        "level",       "tasks",  "triangles",     "large_tasks",
        "medium_tasks", "small_tasks", "groups", "reduce_groups", "bytes"};
    return columns;
}

BuildFloors build_floors(double bytes, int launches, const DeviceLimits& limits) {
    BuildFloors f;
    if (limits.copy_gb_per_s > 0) f.bytes_ms = bytes / (limits.copy_gb_per_s * 1e6);
    f.launch_ms = launches * limits.launch_us * 1e-3;
    return f;
}

void run_build_bench(const BuildBenchOptions& o) {
    o.settings.validate();
    ClContext cl(DeviceRequest(parse_device_type(o.device), o.platform));
    if (!cl.warning().empty()) std::fprintf(stderr, "warning: %s\n", cl.warning().c_str());
    const std::unique_ptr<Sequence> sequence = open_sequence_warning_on_stderr(o.scene);
    const std::vector<int> frames = frame_list(o, sequence->duration_s());
    std::filesystem::create_directories(o.out);
    const DeviceLimits limits = write_machine_csv(cl, o.out);
    std::printf("# %s: copy %.2f GB/s, launch %.2f us (%.1f us with a host wait)\n",
                cl.device_description().name.c_str(), limits.copy_gb_per_s, limits.launch_us,
                limits.launch_sync_us);

    const auto builder = make_device_builder(kDeviceBuilder, o.settings, cl);
    CsvTable table(build_csv_columns()), levels_table(build_levels_csv_columns());
    CsvTable model_table(gpu_model_csv_columns());
    const GpuSpec* gpu = o.gpu_model.empty() ? nullptr : &gpu_spec(o.gpu_model);
    std::printf("%6s %10s %9s %9s %9s %9s %9s %8s %6s %10s %8s %7s\n", "frame", "triangles",
                "build_ms", "device", "large", "medium", "small", "launches", "levels", "MB moved",
                "floor_ms", "x_floor");
    bool warmed = false;
    for (const int frame : frames) {
        const double time_s = frame / o.fps;
        const FrameScene scene = sequence->evaluate(time_s);
        const int n = static_cast<int>(scene.triangles.size());
        const DeviceTriangles input = upload_triangles(cl, scene.triangles);
        if (!warmed) builder->build(input);  // JIT per local size (kernels/NOTES.md)
        warmed = true;
        std::vector<BuildTimings> runs;
        std::vector<double> totals;
        DeviceBvh bvh;
        for (int r = 0; r < o.repeat; ++r) {
            bvh = builder->build(input);
            runs.push_back(builder->last_timings());
            totals.push_back(runs.back().total_ms);
        }
        // Report the run whose total is the median, so its breakdown adds up.
        std::vector<std::size_t> order(runs.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return totals[a] < totals[b]; });
        const BuildTimings& t = runs[order[order.size() / 2]];

        const double sah = builder->last_tree_stats().sah_cost;
        const std::vector<LevelWork> work = level_work(builder->last_levels());
        const BuildTraffic traffic = estimate_build_traffic(n, bvh.node_count, work, o.settings);
        const BuildFloors floors = build_floors(traffic.total_bytes, t.launches, limits);
        const double ratio = floors.total_ms() > 0 ? t.total_ms / floors.total_ms() : 0;
        table.add_row({csv_number(frame),
                       csv_number(time_s),
                       csv_number(n),
                       csv_number(t.total_ms),
                       csv_number(*std::min_element(totals.begin(), totals.end())),
                       csv_number(t.device_ms),
                       csv_number(t.total_ms - t.device_ms),
                       csv_number(t.large_ms),
                       csv_number(t.medium_ms),
                       csv_number(t.small_ms),
                       csv_number(t.bin_ms),
                       csv_number(t.split_ms),
                       csv_number(t.partition_ms),
                       csv_number(t.other_ms),
                       csv_number(t.launches),
                       csv_number(t.levels),
                       csv_number(traffic.total_bytes),
                       csv_number(sah),
                       csv_number(bvh.node_count),
                       csv_number(floors.bytes_ms),
                       csv_number(floors.launch_ms),
                       csv_number(floors.total_ms()),
                       csv_number(ratio),
                       cl.device_description().name});
        const std::span<const LevelCounters> counters = builder->last_levels();
        for (std::size_t l = 0; l < counters.size(); ++l) {
            const LevelCounters& c = counters[l];
            levels_table.add_row(
                {csv_number(frame), csv_number(static_cast<int>(l)), csv_number(c.tasks),
                 csv_number(c.triangles), csv_number(c.large_tasks), csv_number(c.medium_tasks),
                 csv_number(c.small_tasks), csv_number(c.large_groups + c.medium_groups),
                 csv_number(c.reduce_groups), csv_number(traffic.level_bytes[l])});
        }
        std::printf("%6d %10d %9.2f %9.2f %9.2f %9.2f %9.2f %8d %6d %10.1f %8.2f %7.1f\n", frame, n,
                    t.total_ms, t.device_ms, t.large_ms, t.medium_ms, t.small_ms, t.launches,
                    t.levels, traffic.total_bytes / 1e6, floors.total_ms(), ratio);
        if (gpu) {
            const GpuBuildPrediction p =
                predict_gpu_build(*gpu, work, n, bvh.node_count, o.settings);
            std::printf(
                "       predicted on %s: %.2f ms (memory %.2f, launches %.2f, planning "
                "%.2f, host syncs %.2f, subtrees %.2f; goal < %.0f ms at 1M)\n",
                gpu->title.c_str(), p.total_ms(), p.memory_ms, p.launch_ms, p.planning_ms,
                p.sync_ms, p.subtree_ms, kGpuBuildGoalMs);
            model_table.add_row(gpu_model_csv_row(o.scene, frame, n, *gpu, p, t.total_ms,
                                                  cl.device_description().name));
        }
        std::fflush(stdout);
    }
    table.write(path_in(o.out, "build.csv"));
    levels_table.write(path_in(o.out, "build_levels.csv"));
    if (gpu) {
        model_table.write(path_in(o.out, "gpu_model.csv"));
        std::printf("wrote %s\n", path_in(o.out, "gpu_model.csv").c_str());
    }
    std::printf("wrote %s, %s, %s\n", path_in(o.out, "build.csv").c_str(),
                path_in(o.out, "build_levels.csv").c_str(), path_in(o.out, "machine.csv").c_str());
    if (plot_build(o.out))
        std::printf("wrote %s\n", path_in(o.out, "build.png").c_str());
    else
        std::printf("gnuplot not found: build.png not drawn (build.gp and build.dat written)\n");
}

bool plot_build(const std::string& dir) {
    const CsvTable t = CsvTable::read(path_in(dir, "build.csv"));
    PlotSpec spec;
    spec.title = "device BVH build per frame";
    spec.x_label = "frame";
    spec.y_label = "ms";
    const char* columns[] = {"build_ms", "device_ms",        "large_ms", "medium_ms",
                             "small_ms", "host_overhead_ms", "floor_ms"};
    for (const char* column : columns) {
        PlotSeries s;
        s.title = column;
        for (std::size_t r = 0; r < t.row_count(); ++r)
            s.points.emplace_back(t.number(r, "frame"), t.number(r, column));
        spec.series.push_back(std::move(s));
    }
    return draw_plot(spec, path_in(dir, "build.png"));
}

}  // namespace reel
