#include "renderer/bench/scale_report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "bvh/builder.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/embree_dynamic_scene.h"
#include "renderer/bench/embree_scene.h"
#include "renderer/bench/report_text.h"
#include "renderer/plot/csv_table.h"

namespace reel {
namespace {

// A paper figure is set beside reel's nearest gpu point only within this factor of its size.
constexpr double kComparableSizeFactor = 2.0;

std::string count_text(long long n) {
    if (n >= 1000000 && n % 100000 == 0) return fixed(n / 1e6, n % 1000000 ? 1 : 0) + "M";
    if (n >= 1000 && n % 1000 == 0) return std::to_string(n / 1000) + "K";
    return std::to_string(n);
}

// One point of scale.csv: a mesh at a triangle count, with its rows by builder.
struct Point {
    std::string mesh;
    long long triangles = 0;
    std::map<std::string, std::size_t> rows;  // builder -> row
};

std::vector<Point> points_of(const CsvTable& t) {
    std::vector<Point> points;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        const std::string& mesh = t.cell(r, "mesh");
        const auto n = static_cast<long long>(t.number(r, "triangles"));
        if (points.empty() || points.back().mesh != mesh || points.back().triangles != n)
            points.push_back({mesh, n, {}});
        points.back().rows[t.cell(r, "builder")] = r;
    }
    return points;
}

// The gpu rows' floors: scale.csv's own (measured in its run) where it has them; older files
// get them from machine.csv's limits.
std::string all_rows_table(const CsvTable& t, double gb_per_s, double launch_us) {
    const bool has_bytes = t.has_column("bytes_moved");
    const bool own_floors = t.has_column("ratio_to_floor");
    std::vector<std::string> header = {"mesh", "triangles", "builder", "build ms", "Mtris/s"};
    if (t.has_column("ratio_to_embree")) header.push_back("x embree");
    if (t.has_column("ratio_to_embree_scene")) header.push_back("x embree-scene");
    // Newer files: the ratio to the per-frame LOW scene and the scene anchors' casts.
    const bool has_low = t.has_column("ratio_to_embree_scene_low");
    if (has_low) header.insert(header.end(), {"x embree-scene-low", "cast ms"});
    header.push_back("SAH");
    if (t.has_column("sah_over_sweep")) header.push_back("SAH / sweep");
    for (const char* h : {"launches", "levels", "device"}) header.push_back(h);
    if (has_bytes)
        for (const char* h : {"MB moved", "bytes floor ms", "launch floor ms", "x floor"})
            header.push_back(h);
    MdTable md(header);
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        std::vector<std::string> row = {t.cell(r, "mesh"), t.cell(r, "triangles"),
                                        t.cell(r, "builder"), fixed(t.number(r, "build_ms_median")),
                                        fixed(t.number(r, "mtris_per_s"))};
        if (t.has_column("ratio_to_embree"))
            row.push_back(fixed(t.number(r, "ratio_to_embree"), 3));
        if (t.has_column("ratio_to_embree_scene"))
            row.push_back(fixed(t.number(r, "ratio_to_embree_scene"), 3));
        if (has_low)
            row.insert(row.end(), {fixed(t.number(r, "ratio_to_embree_scene_low"), 3),
                                   fixed(t.number(r, "cast_ms"))});
        row.push_back(fixed(t.number(r, "sah_cost"), 3));
        if (t.has_column("sah_over_sweep")) row.push_back(fixed(t.number(r, "sah_over_sweep"), 4));
        for (const char* c : {"launches", "levels", "device"}) row.push_back(t.cell(r, c));
        if (has_bytes) {
            const double bytes = t.number(r, "bytes_moved");
            if (bytes > 0 && own_floors) {
                row.insert(row.end(),
                           {fixed(bytes / 1e6, 1), fixed(t.number(r, "bytes_floor_ms"), 3),
                            fixed(t.number(r, "launch_floor_ms"), 3),
                            fixed(t.number(r, "ratio_to_floor"), 1)});
            } else if (bytes > 0) {
                const BuildFloors f = build_floors(bytes, static_cast<int>(t.number(r, "launches")),
                                                   DeviceLimits{gb_per_s, 0, launch_us, 0});
                row.insert(row.end(),
                           {fixed(bytes / 1e6, 1), fixed(f.bytes_ms, 3), fixed(f.launch_ms, 3),
                            fixed(t.number(r, "build_ms_median") / f.total_ms(), 1)});
            } else {
                row.insert(row.end(), {"-", "-", "-", "-"});
            }
        }
        md.add(row);
    }
    return md.str();
}

// One row per point, one build-ms column per builder; then the gpu builder's Mtris/s, its
// time over each Embree quality's, and the SAH of gpu and embree over the sweep oracle.
std::string side_by_side_table(const CsvTable& t, const std::vector<Point>& points) {
    std::vector<std::string> builders;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        const std::string& b = t.cell(r, "builder");
        if (std::find(builders.begin(), builders.end(), b) == builders.end()) builders.push_back(b);
    }
    auto has = [&](const char* b) {
        return std::find(builders.begin(), builders.end(), b) != builders.end();
    };
    std::vector<std::string> header = {"mesh", "triangles"};
    for (const std::string& b : builders) header.push_back(b + " ms");
    const bool gpu = has(kDeviceBuilder);
    std::vector<std::string> ratio_to;  // the Embree builds present, the scene builds first
    for (const char* e : {kEmbreeSceneLowAnchor, kEmbreeSceneAnchor, "embree", "embree-medium"})
        if (gpu && has(e)) ratio_to.push_back(e);
    std::vector<std::string> sah_of;  // builders whose SAH is set against sweep's
    for (const char* b : {kDeviceBuilder, "embree", "embree-medium"})
        if (has("sweep") && has(b)) sah_of.push_back(b);
    if (gpu) header.push_back("gpu Mtris/s");
    for (const std::string& e : ratio_to) header.push_back("gpu time / " + e);
    for (const std::string& b : sah_of) header.push_back(b + " SAH / sweep");
    MdTable md(header);
    for (const Point& p : points) {
        std::vector<std::string> row = {p.mesh, std::to_string(p.triangles)};
        auto ms = [&](const std::string& b) {
            const auto it = p.rows.find(b);
            return it == p.rows.end() ? NAN : t.number(it->second, "build_ms_median");
        };
        auto sah = [&](const std::string& b) {
            const auto it = p.rows.find(b);
            return it == p.rows.end() ? NAN : t.number(it->second, "sah_cost");
        };
        for (const std::string& b : builders) row.push_back(p.rows.count(b) ? fixed(ms(b)) : "-");
        if (gpu)
            row.push_back(p.rows.count(kDeviceBuilder)
                              ? fixed(t.number(p.rows.at(kDeviceBuilder), "mtris_per_s"))
                              : "-");
        for (const std::string& e : ratio_to) {
            const double r = ms(kDeviceBuilder) / ms(e);
            row.push_back(std::isfinite(r) ? fixed(r, 2) : "-");
        }
        for (const std::string& b : sah_of) {
            const double r = sah(b) / sah("sweep");
            row.push_back(std::isfinite(r) ? fixed(r, 3) : "-");
        }
        md.add(row);
    }
    return md.str();
}

std::string paper_table(const CsvTable& t, const std::vector<Point>& points,
                        const std::string& machine_device) {
    std::string s =
        "### Against the paper (orientation, not a ratio)\n\n"
        "Sopin, Bogolepov and Ulyanov (GraphiCon 2011) measured their builder on an NVIDIA "
        "GTX 480 (2011) with their own scenes; reel's figures are this run's `gpu` builder on " +
        (machine_device.empty() ? std::string("this report's device") : machine_device) +
        ", at the measured point nearest in triangle count (within " +
        fixed(kComparableSizeFactor, 0) +
        "x). Different machines, meshes and years: set side by side for orientation, not "
        "divided.\n\n";
    MdTable md({"paper triangles", "paper ms (GTX 480)", "paper Mtris/s", "reel mesh",
                "reel triangles", "reel gpu ms", "reel gpu Mtris/s", "reel device",
                "embree ms (same machine as reel)"});
    for (const PaperFigure& f : paper_figures()) {
        const Point* best = nullptr;
        double best_distance = std::log(kComparableSizeFactor);
        for (const Point& p : points) {
            if (!p.rows.count(kDeviceBuilder) || p.triangles <= 0) continue;
            const double d = std::abs(std::log(static_cast<double>(p.triangles) / f.triangles));
            if (d <= best_distance) best = &p, best_distance = d;
        }
        std::vector<std::string> row = {count_text(f.triangles), fixed(f.build_ms, 0),
                                        fixed(f.triangles / (f.build_ms * 1e3))};
        if (best) {
            const std::size_t r = best->rows.at(kDeviceBuilder);
            const auto e = best->rows.find("embree");
            row.insert(
                row.end(),
                {best->mesh, std::to_string(best->triangles), fixed(t.number(r, "build_ms_median")),
                 fixed(t.number(r, "mtris_per_s")), t.cell(r, "device"),
                 e != best->rows.end() ? fixed(t.number(e->second, "build_ms_median")) : "-"});
        } else {
            row.insert(row.end(),
                       {"no gpu point within " + fixed(kComparableSizeFactor, 0) + "x of this size",
                        "-", "-", "-", "-", "-"});
        }
        md.add(row);
    }
    return s + md.str();
}

}  // namespace

const std::vector<PaperFigure>& paper_figures() {
    static const std::vector<PaperFigure> figures = {
        {174000, 40}, {284000, 68}, {2200000, 362}, {3200000, 697}};
    return figures;
}

std::string scale_report_section(const std::string& dir, double gb_per_s, double launch_us,
                                 const std::string& machine_device) {
    const CsvTable t = CsvTable::read(path_in(dir, "scale.csv"));
    const std::vector<Point> points = points_of(t);
    std::string s = "## Build time against triangle count (`reel bench scale`)\n\n";
    s += "Median build time of the repetitions, every builder on the same mesh in interleaved "
         "runs. *embree-scene* is Embree's own scene build (one triangle geometry, "
         "rtcCommitScene at the scene's default quality, every hardware thread): the build an "
         "Embree user gets, timed only, since reel cannot read its tree. *embree-scene-low* is "
         "the per-frame loop of an Embree user: one dynamic LOW-quality scene kept across "
         "rounds, its vertex buffer rewritten and updated before each build (rtcCommitGeometry "
         "and rtcCommitScene timed). *cast ms*: rtcIntersect1 of the framing camera's primary "
         "rays into a scene anchor's tree. *embree* and "
         "*embree-medium* are rtcBuildBVH into reel's node layout. *x embree*, *x embree-scene*, "
         "*x embree-scene-low*: "
         "build time over theirs on the same mesh; *SAH / sweep*: SAH cost over the full-sweep "
         "oracle's (skipped above its size limit).\n\n";
    s += "### Side by side\n\n" + side_by_side_table(t, points);
    s += "### Every row\n\n";
    if (t.has_column("bytes_moved")) s += floors_text();
    s += all_rows_table(t, gb_per_s, launch_us);
    s += paper_table(t, points, machine_device);
    // The speed-vs-error plots (the front with the candidates the run kept in candidates.csv).
    return s + image_link(dir, "scale.png", "build time against triangles") +
           image_link(dir, "scale_frame_error.png", "frame time against tree quality") +
           image_link(dir, "scale_front.png", "build time against tree quality, per builder");
}

}  // namespace reel
