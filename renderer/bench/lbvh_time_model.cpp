#include "renderer/bench/lbvh_time_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bvh/ceil_div.h"
#include "bvh/lbvh_builder.h"
#include "bvh/lbvh_launch_plan.h"
#include "kernels/shared/aabb.h"
#include "kernels/shared/build_types.h"
#include "kernels/shared/bvh_node.h"
#include "kernels/shared/lbvh_types.h"

namespace reel {
namespace {

// The records the kernels move (kernels/shared/), in bytes.
constexpr double kPair = sizeof(cl_ulong);  // (code << 32 | id)
constexpr double kId = sizeof(cl_int);
constexpr double kCount = sizeof(cl_int);  // a histogram entry or a group's split count
constexpr double kBox = sizeof(Aabb);
constexpr double kNode = sizeof(LbvhNode);
constexpr double kSummary = sizeof(LbvhSummary);
constexpr double kPlacement = sizeof(cl_int2);
constexpr double kLevelRecord = sizeof(LbvhLevel);

// Per element of each launch (lbvh_time_model.h lists them).
constexpr double kMortonPerTriangle = kBox + kPair;
constexpr double kCountPerPair = kPair;            // radix_count
constexpr double kScatterPerPair = kPair + kPair;  // radix_scatter
constexpr double kLevelCountPerNode = kNode;
constexpr double kLevelWritePerNode = kNode;
constexpr double kLevelWritePerSplit = 2 * kPair + 2 * kNode + kId;  // ends; children, index
constexpr double kSummarizePerNode = kNode + kSummary + kId;
constexpr double kSummarizePerSplit = 2 * (kSummary + kId);
constexpr double kSummarizePerTriangle = kId + kBox;
constexpr double kPlacePerNode = 2 * kNode + kPlacement + kSummary + kId + kPlacement;
constexpr double kEmitPerHierarchyNode = kPlacement;
constexpr double kEmitPerBvhNode = kNode + kSummary + sizeof(BvhNode);

// One launch's memory time and its stage's running sums.
struct StageSum {
    LbvhStagePrediction stage;
    const GpuSpec& gpu;
    GpuLaunchShape shape;

    // `bytes` moved by a launch over `elements`, at the share of the SMs its groups with
    // elements fill (at least one group's: the SM that runs it).
    void add(double bytes, long long elements) {
        const long long groups = std::min<long long>(
            shape.bounds_groups, ceil_div(std::max(0LL, elements), shape.wg_plan));
        const double fill = std::clamp(static_cast<double>(groups) / gpu.sms, 1.0 / gpu.sms, 1.0);
        stage.bytes += bytes;
        stage.memory_ms += bytes / (gpu.bandwidth_gb_s * gpu.bandwidth_efficiency * 1e6 * fill);
    }
};

// The split search's dependent probes at a level of `nodes` of n triangles: a binary search
// over the mean node, n / nodes (kernels/build/lbvh/hierarchy.h, lbvh_split_position).
int search_probes(long long n, long long nodes) {
    return static_cast<int>(
        std::ceil(std::log2(std::max(2.0, static_cast<double>(n) / static_cast<double>(nodes)))));
}

}  // namespace

LbvhBuildPrediction predict_lbvh_build(const GpuSpec& gpu, std::span<const int> level_nodes,
                                       long long triangles, long long nodes) {
    LbvhBuildPrediction p;
    p.total.builder = kLbvhBuilder;
    if (triangles == 0 || level_nodes.empty()) return p;  // nothing is launched
    const long long n = triangles;
    const GpuLaunchShape shape = modelled_gpu_shape();
    const double groups = shape.bounds_groups;
    const int levels = static_cast<int>(level_nodes.size());
    const LbvhLaunches launches = lbvh_launches(levels);
    auto stage = [&](const char* name, int count) {
        StageSum s{{}, gpu, shape};
        s.stage.name = name;
        s.stage.launches = count;
        s.stage.launch_ms = count * gpu.launch_us * 1e-3;
        return s;
    };

    StageSum bounds = stage("bounds", launches.bounds);
    bounds.add(kBoundsBytesPerTriangle * n, n);          // prim_bounds
    bounds.add(groups * sizeof(Bounds6) + 2 * kBox, 1);  // reduce_bounds, one group
    bounds.add(kMortonPerTriangle * n, n);               // morton_codes

    StageSum sort = stage("sort", launches.sort);
    const double histograms = groups * REEL_RADIX_DIGITS * kCount;
    for (int pass = 0; pass < kLbvhSortPasses; ++pass) {
        const bool last = pass + 1 == kLbvhSortPasses;
        sort.add(kCountPerPair * n + histograms, n);  // radix_count
        sort.add(2 * histograms, static_cast<long long>(groups) * REEL_RADIX_DIGITS);  // offsets
        sort.add((kScatterPerPair + (last ? kId : 0)) * n + histograms, n);  // radix_scatter
    }

    // Top-down: level k splits into level k + 1, which holds two children per split.
    StageSum hierarchy = stage("hierarchy", launches.hierarchy);
    hierarchy.add(kNode + kLevelRecord, 1);  // lbvh_root
    long long hierarchy_nodes = 0;
    for (int k = 0; k < levels; ++k) {
        const long long c = level_nodes[k];
        hierarchy_nodes += c;
        if (c == 0) ++p.empty_levels;
        if (k + 1 == levels) break;  // the last level splits no further
        const long long splits = level_nodes[k + 1] / 2;
        const int probes = splits > 0 ? search_probes(n, c) : 0;
        hierarchy.add(kLevelCountPerNode * c + groups * kCount, c);              // level_count
        hierarchy.add(2 * groups * kCount + kLevelRecord, shape.bounds_groups);  // level_offsets
        hierarchy.add(kLevelWritePerNode * c + (kLevelWritePerSplit + probes * kPair) * splits,
                      c);  // level_write
        hierarchy.stage.planning_ms += probes * gpu.memory_latency_us * 1e-3;
    }

    StageSum summarize = stage("summarize", launches.summarize);
    for (int k = 0; k < levels; ++k) {
        const long long c = level_nodes[k];
        const long long splits = k + 1 < levels ? level_nodes[k + 1] / 2 : 0;
        summarize.add(kSummarizePerNode * c + kSummarizePerSplit * splits, c);
    }
    summarize.add(kSummarizePerTriangle * n, n);  // the leaves' triangles, once

    StageSum place = stage("place", launches.place + launches.emit);
    for (int k = 0; k < levels; ++k) place.add(kPlacePerNode * level_nodes[k], level_nodes[k]);
    place.add(kEmitPerHierarchyNode * hierarchy_nodes + kEmitPerBvhNode * nodes, hierarchy_nodes);

    GpuBuildPrediction& t = p.total;
    for (const StageSum* s : {&bounds, &sort, &hierarchy, &summarize, &place}) {
        p.stages.push_back(s->stage);
        t.memory_ms += s->stage.memory_ms;
        t.launch_ms += s->stage.launch_ms;
        t.planning_ms += s->stage.planning_ms;
        t.launches += s->stage.launches;
        t.bytes += s->stage.bytes;
    }
    t.sync_ms = gpu.sync_us * 1e-3;  // the one wait, at the end
    t.levels = levels;
    return p;
}

std::string lbvh_stages_text(const LbvhBuildPrediction& p) {
    char part[160];
    std::snprintf(part, sizeof part, "%d levels queued, %d past the tree's depth: ", p.total.levels,
                  p.empty_levels);
    std::string text = part;
    for (const LbvhStagePrediction& s : p.stages) {
        std::snprintf(part, sizeof part,
                      "%s%s %.3f ms (%d launches %.3f, memory %.3f, split search %.3f)",
                      &s == &p.stages.front() ? "" : "; ", s.name.c_str(), s.total_ms(), s.launches,
                      s.launch_ms, s.memory_ms, s.planning_ms);
        text += part;
    }
    return text;
}

std::string lbvh_model_assumptions(const GpuSpec& g) {
    const GpuLaunchShape shape = modelled_gpu_shape();
    char text[2048];
    std::snprintf(
        text, sizeof text,
        "- lbvh, a GPU shape that is not implemented (today's is a CPU's: a few groups of 8 "
        "work-items, contiguous chunks, serial scans): the same launches, each over %d groups "
        "of %d work-items taking %d consecutive elements at a time, one radix histogram per "
        "group in local memory, and the scans device-wide single-pass scans in their one "
        "launch.\n"
        "- lbvh memory: each launch's bytes (renderer/bench/lbvh_time_model.h) at %.0f%% of "
        "the bandwidth, scaled by the share of the %d SMs its groups with elements fill.\n"
        "- lbvh launches: %.1f us per kernel of the launch plan (bvh/lbvh_launch_plan.h), the "
        "levels queued past the tree's depth included.\n"
        "- lbvh split search (in the planning column): per level, ceil(log2(n / the level's "
        "nodes)) dependent probes at %.2f us; the other launches' round trips are taken to "
        "be inside the launch latency.\n"
        "- lbvh host sync: one, at the end (%.0f us). Not modelled: caches, the two buffer "
        "fills, overlap between launches. The terms add.\n",
        shape.bounds_groups, shape.wg_plan, shape.wg_plan, 100 * g.bandwidth_efficiency, g.sms,
        g.launch_us, g.memory_latency_us, g.sync_us);
    return text;
}

}  // namespace reel
