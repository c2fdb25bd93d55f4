#include "renderer/bench/report.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include "bvh/lbvh_builder.h"
#include "kernels/host/error.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/gpu_time_model.h"
#include "renderer/bench/lbvh_time_model.h"
#include "renderer/bench/report_text.h"
#include "renderer/bench/scale_plots.h"
#include "renderer/bench/scale_report.h"
#include "renderer/bench/speed_error.h"
#include "renderer/bench/trace_bench.h"
#include "renderer/plot/csv_table.h"
#include "renderer/plot/plot.h"

namespace reel {
namespace {

struct Limits {
    double gb_per_s = 0, launch_us = 0, launch_sync_us = 0;
};

std::string machine_section(const CsvTable& m, Limits& limits) {
    limits.gb_per_s = m.number(0, "copy_gb_per_s");
    limits.launch_us = m.number(0, "launch_us");
    limits.launch_sync_us = m.number(0, "launch_sync_us");
    std::string s = "## Machine\n\n";
    s += "- CPU: " + m.cell(0, "cpu_model") + " (" + m.cell(0, "cpu_threads") +
         " logical processors in /proc/cpuinfo)\n";
    if (m.cell(0, "device").empty())
        return s +
               "- OpenCL device: none. The last `reel bench` command that wrote into this "
               "folder ran no device builder (`reel bench scale` without gpu), so no device "
               "limits were measured.\n\n";
    s += "- OpenCL device: " + m.cell(0, "device") + " (" + m.cell(0, "device_type") + ")\n";
    s += "- Measured by the last `reel bench` command that wrote into this folder (build.csv "
         "and scale.csv keep the floors of their own runs): copy bandwidth " +
         fixed(limits.gb_per_s) + " GB/s (read + write, float4 copy kernel over 2 x " +
         fixed(m.number(0, "copy_bytes") / (1 << 20), 0) +
         " MiB, best of 5); empty-kernel launch " + fixed(limits.launch_us) + " us back to back, " +
         fixed(limits.launch_sync_us) + " us with a clFinish after each.\n\n";
    return s;
}

std::string build_section(const std::string& dir, const Limits&) {
    const CsvTable t = CsvTable::read(path_in(dir, "build.csv"));
    std::string s = "## Device build per frame (`reel bench build`)\n\n";
    if (t.row_count() == 0) return s + "No frames.\n\n";
    s += "Device: " + t.cell(0, "device") +
         ". Times are the median of the repetitions, from "
         "OpenCL profiling events; host overhead = host wall time of the build - kernel time.\n\n";
    s += floors_text();
    MdTable md({"frame", "triangles", "build ms", "device ms", "host ovh ms", "large", "medium",
                "small", "bin", "split", "partition", "launches", "levels", "MB moved", "SAH",
                "bytes floor ms", "launch floor ms", "x floor"});
    double sum_ratio = 0;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        md.add({t.cell(r, "frame"), t.cell(r, "triangles"), fixed(t.number(r, "build_ms")),
                fixed(t.number(r, "device_ms")), fixed(t.number(r, "host_overhead_ms")),
                fixed(t.number(r, "large_ms")), fixed(t.number(r, "medium_ms")),
                fixed(t.number(r, "small_ms")), fixed(t.number(r, "bin_ms")),
                fixed(t.number(r, "split_ms")), fixed(t.number(r, "partition_ms")),
                t.cell(r, "launches"), t.cell(r, "levels"),
                fixed(t.number(r, "bytes_moved") / 1e6, 1), fixed(t.number(r, "sah_cost"), 3),
                fixed(t.number(r, "bytes_floor_ms"), 3), fixed(t.number(r, "launch_floor_ms"), 3),
                fixed(t.number(r, "ratio_to_floor"), 1)});
        sum_ratio += t.number(r, "ratio_to_floor");
    }
    s += md.str();
    s += "Mean measured/floor over " + std::to_string(t.row_count()) +
         " frames: " + fixed(sum_ratio / t.row_count(), 1) + "x.\n\n";
    if (exists_in(dir, "build_levels.csv"))
        s += "Per-level tasks, triangles, groups and modelled bytes: build_levels.csv.\n\n";
    return s + image_link(dir, "build.png", "build time per frame");
}

// gpu_model.csv (`reel bench build|scale --gpu-model`): the predicted build on a named GPU,
// its terms, the assumptions, and the verdict at the point nearest 1M triangles, per builder
// predicted (files without the builder column hold the gpu builder's rows only).
std::string gpu_model_section(const std::string& dir) {
    const CsvTable t = CsvTable::read(path_in(dir, "gpu_model.csv"));
    std::string s = "## Predicted device build on a GPU (`--gpu-model`)\n\n";
    if (t.row_count() == 0) return s + "No rows.\n\n";
    const GpuSpec& gpu = gpu_spec(t.cell(0, "gpu"));
    const bool has_builder = t.has_column("builder");
    auto builder_of = [&](std::size_t r) {
        return has_builder ? t.cell(r, "builder") : std::string(kDeviceBuilder);
    };
    // The row nearest 1M triangles of each builder, in the order the builders first appear.
    std::vector<std::string> builders;
    std::map<std::string, std::size_t> nearest;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        const std::string b = builder_of(r);
        const auto [at, added] = nearest.emplace(b, r);
        if (added) builders.push_back(b);
        if (std::abs(t.number(r, "triangles") - 1e6) <
            std::abs(t.number(at->second, "triangles") - 1e6))
            at->second = r;
    }
    s += "A model, not a measurement: no GPU has run reel yet (tests/gpu/bench-on-device.sh "
         "writes this file from a real run beside the prediction). Per level of the build "
         "measured here (same split decisions on any device), from renderer/bench/"
         "gpu_time_model.h:\n\n" +
         gpu_model_assumptions(gpu) + "\n";
    if (nearest.count(kLbvhBuilder))
        s += "The lbvh rows, from renderer/bench/lbvh_time_model.h (the planning column holds "
             "its split search; the levels column the levels it queues):\n\n" +
             lbvh_model_assumptions(gpu) + "\n";
    MdTable md({"scene", "builder", "frame", "triangles", "memory ms", "launches ms", "planning ms",
                "host syncs ms", "subtrees ms", "launches", "levels", "predicted ms",
                "measured here ms"});
    for (std::size_t r = 0; r < t.row_count(); ++r)
        md.add({t.cell(r, "scene"), builder_of(r), t.cell(r, "frame"), t.cell(r, "triangles"),
                fixed(t.number(r, "memory_ms"), 3), fixed(t.number(r, "launch_ms"), 3),
                fixed(t.number(r, "planning_ms"), 3), fixed(t.number(r, "sync_ms"), 3),
                fixed(t.number(r, "subtree_ms"), 3), t.cell(r, "launches"), t.cell(r, "levels"),
                fixed(t.number(r, "predicted_ms"), 2), fixed(t.number(r, "measured_ms"), 1)});
    s += md.str();
    for (const std::string& b : builders) {
        const std::size_t r = nearest.at(b);
        const double n = t.number(r, "triangles"), predicted = t.number(r, "predicted_ms");
        if (n >= 0.8e6 && n <= 1.25e6)
            s +=
                "At " + fixed(n, 0) + " triangles the model predicts " + fixed(predicted, 2) +
                " ms for `" + b + "` on the " + gpu.title + " against the goal of < " +
                fixed(kGpuBuildGoalMs, 0) + " ms: " +
                (predicted < kGpuBuildGoalMs ? "inside it, if the assumptions hold." : "over it.") +
                " Measured on this machine's device the same build took " +
                fixed(t.number(r, "measured_ms"), 1) + " ms (" + t.cell(r, "measured_device") +
                ").\n\n";
        else
            s += "No `" + b +
                 "` point near 1M triangles: run `reel bench scale --sizes 1000000 "
                 "--gpu-model " +
                 gpu.name + "` for the goal's comparison.\n\n";
    }
    return s;
}

std::string trace_section(const std::string& dir) {
    std::string s = "## Trace (`reel bench trace`)\n\n";
    const CsvTable t = CsvTable::read(path_in(dir, "trace.csv"));
    s += "Ray kinds are separated by three timed configurations of the same frame: primary "
         "only (no lights, max_depth 0), primary + shadow (lights, max_depth 0), full; shadow "
         "= extra shadow rays / extra time, secondary = secondary rays / (extra time minus "
         "their shadow rays at the shadow rate). The anchor is Embree rtcIntersect1 on the "
         "same primary rays (same camera and sample grid), BVH quality HIGH, on the listed "
         "std::threads taking chunks of 64 rays on demand, one pass right after each "
         "repetition's primary run and cast; reel/embree is the median of the per-repetition "
         "ratios. Traversal reads the 8-wide "
         "layout derived on the device from each BVH; its conversion (layout ms) is inside "
         "trace ms and the primary rate, and left out of the second ratio, as Embree's own "
         "build is left out of its time.\n\n"
         "The primary rate above includes what the Whitted kernel does besides traversal "
         "(shading the hit, the image, the ray counts). The cast columns compare like for "
         "like: the same primary rays through the same traversal, closest hit only, written "
         "out per ray as rtcIntersect1 fills its ray-hit record, timed right before the same "
         "Embree pass; cast/embree is the ratio the goal (>= 0.5) is about. Same hit = rays "
         "whose triangle (or miss) is the one Embree reports.\n\n";
    MdTable md({"scene", "triangles", "image", "primary Mrays/s", "shadow Mrays/s",
                "secondary Mrays/s", "full frame Mrays/s", "embree Mrays/s (threads)",
                "reel/embree", "without layout", "layout ms", "hit agreement", "cast Mrays/s",
                "cast/embree", "cast without layout", "same hit"});
    for (std::size_t r = 0; r < t.row_count(); ++r)
        md.add({t.cell(r, "scene"), t.cell(r, "triangles"),
                t.cell(r, "width") + "x" + t.cell(r, "height") + " spp " + t.cell(r, "spp"),
                fixed(t.number(r, "primary_mrays")), fixed(t.number(r, "shadow_mrays")),
                fixed(t.number(r, "secondary_mrays")), fixed(t.number(r, "full_mrays")),
                fixed(t.number(r, "anchor_mrays")) + " (" + t.cell(r, "anchor_threads") + ")",
                fixed(t.number(r, "reel_over_anchor"), 3),
                fixed(t.number(r, "reel_over_anchor_no_layout"), 3),
                fixed(t.number(r, "layout_ms")), fixed(t.number(r, "hit_agreement"), 4),
                fixed(t.number(r, "cast_mrays")), fixed(t.number(r, "cast_over_anchor"), 3),
                fixed(t.number(r, "cast_over_anchor_no_layout"), 3),
                fixed(t.number(r, "cast_agreement"), 4)});
    s += md.str();
    if (exists_in(dir, "trace_builders.csv")) {
        const CsvTable b = CsvTable::read(path_in(dir, "trace_builders.csv"));
        s +=
            "The same frame traced through each builder's BVH (BVH quality measured by speed):\n\n";
        MdTable mb({"scene", "builder", "build ms", "SAH", "config", "trace ms", "Mrays/s"});
        for (std::size_t r = 0; r < b.row_count(); ++r)
            mb.add({b.cell(r, "scene"), b.cell(r, "builder"), fixed(b.number(r, "build_ms")),
                    fixed(b.number(r, "sah_cost"), 3), b.cell(r, "config"),
                    fixed(b.number(r, "trace_ms")), fixed(b.number(r, "mrays_per_s"))});
        s += mb.str();
    }
    return s + image_link(dir, "trace.png", "trace throughput");
}

// "On the Pareto front: A, B and C." naming the rows whose `column` cell is 1; `front` names
// the front ("Pareto front", "counted Pareto front").
std::string pareto_sentence(const CsvTable& t, const std::function<std::string(std::size_t)>& name,
                            const std::string& column = "pareto",
                            const std::string& front = "Pareto front") {
    std::vector<std::string> names;
    for (std::size_t r = 0; r < t.row_count(); ++r)
        if (t.cell(r, column) == "1") names.push_back(name(r));
    if (names.empty())
        return "No setting is on the " + front + " (no rows, or NaN objectives).\n\n";
    std::string s = "On the " + front + " (" + std::to_string(names.size()) + " of " +
                    std::to_string(t.row_count()) + "): ";
    for (std::size_t i = 0; i < names.size(); ++i)
        s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return s + ".\n\n";
}

std::string speed_error_section(const std::string& dir) {
    std::string s = "## Speed against error (`reel bench error`)\n\n";
    if (exists_in(dir, "speed_error_bvh.csv")) {
        const CsvTable t = CsvTable::read(path_in(dir, "speed_error_bvh.csv"));
        if (t.row_count() > 0)
            s += "BVH settings on " + t.cell(0, "scene") + " (" + t.cell(0, "triangles") +
                 " triangles), gpu builder with top_bins = bins. SAH excess is over the sweep "
                 "oracle with the same leaf size. **Bold** rows are on the Pareto front of "
                 "(build ms, SAH excess, trace ms), which the machine's timing noise moves. "
                 "The counted front uses work that does not move between runs: the build's "
                 "bytes (bytes model) against trace work per ray (wide-node visits x K_T + "
                 "triangle tests x K_I, from the counting trace variant).\n\n";
        MdTable md({"bins", "leaf", "build ms", "build MB", "SAH", "SAH excess", "trace ms",
                    "nodes / ray", "tris / ray", "Pareto", "counted Pareto"});
        for (std::size_t r = 0; r < t.row_count(); ++r) {
            const bool p = t.cell(r, "pareto") == "1";
            auto b = [&](const std::string& x) { return p ? "**" + x + "**" : x; };
            md.add({b(t.cell(r, "bins")), b(t.cell(r, "leaf_size")),
                    b(fixed(t.number(r, "build_ms"))), fixed(t.number(r, "build_bytes") / 1e6),
                    fixed(t.number(r, "sah_cost"), 3),
                    b(fixed(100 * t.number(r, "sah_excess")) + "%"),
                    b(fixed(t.number(r, "trace_ms"))), fixed(t.number(r, "node_visits_per_ray")),
                    fixed(t.number(r, "triangle_tests_per_ray")), p ? "yes" : "",
                    t.cell(r, "pareto_counted") == "1" ? "yes" : ""});
        }
        const auto setting = [&](std::size_t r) {
            return "bins " + t.cell(r, "bins") + " / leaf " + t.cell(r, "leaf_size");
        };
        s += md.str() + pareto_sentence(t, setting) +
             pareto_sentence(t, setting, "pareto_counted", "counted Pareto front");
        s += image_link(dir, "speed_error_bvh.png", "BVH settings");
    }
    if (exists_in(dir, "speed_error_image.csv")) {
        const CsvTable t = CsvTable::read(path_in(dir, "speed_error_image.csv"));
        if (t.row_count() > 0)
            s += "Image error on " + t.cell(0, "scene") + " at " + t.cell(0, "width") + "x" +
                 t.cell(0, "height") +
                 " against the double-precision reference tracer at the "
                 "highest spp, over RGB as `reel compare` measures (PSNR 20 log10(1 / RMSE)). "
                 "Device frame ms = build + "
                 "trace device time; reference ms = its wall time (1 thread). **Bold**: Pareto "
                 "front of (frame ms, RMSE), RMSE compared at 3 significant digits (a smaller "
                 "difference is sampling noise, not an accuracy gain).\n\n";
        MdTable md({"tracer", "spp", "frame ms", "RMSE", "PSNR dB", "max error", "Pareto"});
        for (std::size_t r = 0; r < t.row_count(); ++r) {
            const bool p = t.cell(r, "pareto") == "1";
            auto b = [&](const std::string& x) { return p ? "**" + x + "**" : x; };
            md.add({b(t.cell(r, "tracer")), b(t.cell(r, "spp")), b(fixed(t.number(r, "frame_ms"))),
                    b(fixed(t.number(r, "rmse"), 5)), fixed(t.number(r, "psnr_db")),
                    fixed(t.number(r, "max_error"), 4), p ? "yes" : ""});
        }
        s += md.str() + pareto_sentence(t, [&](std::size_t r) {
                 return t.cell(r, "tracer") + " spp " + t.cell(r, "spp");
             });
        s += image_link(dir, "speed_error_image.png", "image error against time");
    }
    return s;
}

}  // namespace

std::string report_markdown(const std::string& dir) {
    if (!exists_in(dir, "machine.csv"))
        throw Error(path_in(dir, "machine.csv") +
                    ": missing (run a `reel bench` command with --out " + dir + " first)");
    const CsvTable machine = CsvTable::read(path_in(dir, "machine.csv"));
    if (machine.row_count() != 1) throw Error(path_in(dir, "machine.csv") + ": expected one row");
    Limits limits;
    std::string s = "# reel bench report\n\n";
    s += machine_section(machine, limits);
    bool any = false;
    if (exists_in(dir, "build.csv")) s += build_section(dir, limits), any = true;
    if (exists_in(dir, "scale.csv"))
        s +=
            scale_report_section(dir, limits.gb_per_s, limits.launch_us, machine.cell(0, "device")),
            any = true;
    if (exists_in(dir, "gpu_model.csv")) s += gpu_model_section(dir), any = true;
    if (exists_in(dir, "trace.csv")) s += trace_section(dir), any = true;
    if (exists_in(dir, "speed_error_bvh.csv") || exists_in(dir, "speed_error_image.csv"))
        s += speed_error_section(dir), any = true;
    if (!any) s += "No benchmark CSVs in this folder besides machine.csv.\n";
    return s;
}

std::string write_report(const std::string& dir) {
    const std::pair<const char*, std::function<bool(const std::string&)>> plots[] = {
        {"build.csv", plot_build},
        {"scale.csv", plot_scale_all},
        {"trace.csv", plot_trace},
        {"speed_error_bvh.csv", plot_speed_error},
        {"speed_error_image.csv", plot_speed_error}};
    bool missing_gnuplot = false;
    for (const auto& [csv, plot] : plots)
        if (exists_in(dir, csv)) missing_gnuplot |= !plot(dir);
    const std::string text = report_markdown(dir);
    const std::string path = path_in(dir, "report.md");
    std::ofstream out(path);
    if (!out) throw Error(path + ": cannot write");
    out << text;
    if (missing_gnuplot)
        out << "\n(gnuplot was not found: plots are not drawn; their .gp scripts and .dat "
               "points are in this folder.)\n";
    if (!out) throw Error(path + ": write failed");
    return path;
}

}  // namespace reel
