#include "bvh/lbvh_builder.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "bvh/ceil_div.h"
#include "bvh/lbvh_launch_plan.h"
#include "bvh/tree_stats.h"
#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"
#include "kernels/shared/build_types.h"

namespace reel {

template <>
inline constexpr const char* kClTypeName<LbvhLevel> = "LbvhLevel";
template <>
inline constexpr const char* kClTypeName<LbvhNode> = "LbvhNode";
template <>
inline constexpr const char* kClTypeName<LbvhSummary> = "LbvhSummary";
template <>
inline constexpr const char* kClTypeName<LbvhTotals> = "LbvhTotals";

namespace {

constexpr const char* kProgram = "build/lbvh.cl";

// A hierarchy of n leaves has 2n - 1 nodes.
std::size_t hierarchy_size(int n) { return 2 * static_cast<std::size_t>(n) - 1; }

}  // namespace

std::string LbvhLaunchShape::defines() const {
    return "-D REEL_WG_LBVH=" + std::to_string(work_group);
}

LbvhLaunchShape LbvhLaunchShape::for_device(const DeviceDescription& device) {
    LbvhLaunchShape shape;
    shape.groups = std::max(shape.groups, 2 * static_cast<int>(device.compute_units));
    return shape;
}

LbvhBuffers::LbvhBuffers(ClContext& cl, int n, int levels, const LbvhLaunchShape& shape)
    : triangles(n) {
    const std::size_t tris = static_cast<std::size_t>(n), tree = hierarchy_size(n);
    boxes = cl.buffer(tris * sizeof(Aabb));
    bounds_partials = cl.buffer(shape.groups * sizeof(Bounds6));
    root_box = cl.buffer(sizeof(Aabb));
    root_centroids = cl.buffer(sizeof(Aabb));
    first_bad = cl.buffer(sizeof(cl_int));
    for (cl::Buffer& p : pairs) p = cl.buffer(tris * sizeof(cl_ulong));
    ids = cl.buffer(tris * sizeof(cl_int));
    digit_counts = cl.buffer(std::size_t(REEL_RADIX_DIGITS) * shape.items() * sizeof(cl_int));
    partials = cl.buffer(shape.items() * sizeof(cl_int));
    this->levels = cl.buffer((levels + 1) * sizeof(LbvhLevel));
    hierarchy = cl.buffer(tree * sizeof(LbvhNode));
    summaries = cl.buffer(tree * sizeof(LbvhSummary));
    sizes = cl.buffer(tree * sizeof(cl_int));
    placements = cl.buffer(tree * sizeof(cl_int2));
    nodes = cl.buffer(tree * sizeof(BvhNode));
    totals = cl.buffer(sizeof(LbvhTotals));
}

LbvhBuilder::LbvhBuilder(ClContext& cl, const BuildSettings& settings)
    : LbvhBuilder(cl, settings, LbvhLaunchShape::for_device(cl.device_description())) {}

LbvhBuilder::LbvhBuilder(ClContext& cl, const BuildSettings& settings, const LbvhLaunchShape& shape)
    : cl_(cl),
      settings_(validated(settings)),
      shape_(shape),
      stats_(cl, shape.groups, shape.work_group, /*strided_loops=*/false) {
    const std::string defines = shape_.defines();
    auto kernel = [&](const char* name) { return cl_.kernel(kProgram, name, defines); };
    kernels_ = {kernel("prim_bounds"), kernel("reduce_bounds"),   kernel("morton_codes"),
                kernel("radix_count"), kernel("radix_offsets"),   kernel("radix_scatter"),
                kernel("lbvh_root"),   kernel("level_count"),     kernel("level_offsets"),
                kernel("level_write"), kernel("summarize_level"), kernel("place_level"),
                kernel("emit_nodes")};
}

int LbvhBuilder::level_limit(int n) const { return lbvh_level_limit(n, settings_.max_depth); }

void LbvhBuilder::launch(const cl::Kernel& kernel) {
    launches_.push_back(launch_kernel(cl_.queue(), kernel, shape_.items(), shape_.work_group));
}

void LbvhBuilder::launch_bounds(const cl::Buffer& triangles, int n) {
    const LbvhBuffers& b = buffers_;
    Kernels& k = kernels_;
    const int per_group = static_cast<int>(ceil_div(n, shape_.groups));
    // bounds.h also starts an index array, which the sort's last pass overwrites in ids.
    bind_kernel_args(cl_, k.prim_bounds, global<const Triangle>(triangles), n, per_group,
                     global<Aabb>(b.boxes), global<int>(b.ids), global<Bounds6>(b.bounds_partials),
                     global<int>(b.first_bad));
    launch(k.prim_bounds);
    bind_kernel_args(cl_, k.reduce_bounds, global<const Bounds6>(b.bounds_partials), shape_.groups,
                     global<Aabb>(b.root_box), global<Aabb>(b.root_centroids));
    // One group folds the partials.
    launches_.push_back(
        launch_kernel(cl_.queue(), k.reduce_bounds, shape_.work_group, shape_.work_group));
    bind_kernel_args(cl_, k.morton_codes, n, global<const Aabb>(b.boxes),
                     global<const Aabb>(b.root_centroids), global<cl_ulong>(b.pairs[0]));
    launch(k.morton_codes);
}

void LbvhBuilder::launch_sort(int n) {
    const LbvhBuffers& b = buffers_;
    Kernels& k = kernels_;
    for (int pass = 0; pass < kLbvhSortPasses; ++pass) {
        const int from = pass & 1, to = from ^ 1, shift = pass * REEL_RADIX_BITS;
        bind_kernel_args(cl_, k.radix_count, n, global<const cl_ulong>(b.pairs[from]), shift,
                         global<int>(b.digit_counts));
        launch(k.radix_count);
        bind_kernel_args(cl_, k.radix_offsets, global<int>(b.digit_counts), shape_.items());
        launch(k.radix_offsets);
        const int last = pass + 1 == kLbvhSortPasses;
        bind_kernel_args(cl_, k.radix_scatter, n, global<const cl_ulong>(b.pairs[from]), shift,
                         global<const int>(b.digit_counts), global<cl_ulong>(b.pairs[to]), last,
                         global<int>(b.ids));
        launch(k.radix_scatter);
    }
}

void LbvhBuilder::launch_hierarchy(int n, const BuildParams& params) {
    const LbvhBuffers& b = buffers_;
    Kernels& k = kernels_;
    bind_kernel_args(cl_, k.lbvh_root, n, global<LbvhNode>(b.hierarchy),
                     global<LbvhLevel>(b.levels));
    launch(k.lbvh_root);
    const int levels = level_limit(n);
    for (int level = 0; level + 1 < levels; ++level) {
        bind_kernel_args(cl_, k.level_count, level, global<const LbvhLevel>(b.levels),
                         global<const LbvhNode>(b.hierarchy), params, global<int>(b.partials));
        launch(k.level_count);
        bind_kernel_args(cl_, k.level_offsets, level, global<LbvhLevel>(b.levels),
                         global<int>(b.partials), shape_.items(), global<LbvhTotals>(b.totals));
        launch(k.level_offsets);
        bind_kernel_args(cl_, k.level_write, level, global<const LbvhLevel>(b.levels),
                         global<const cl_ulong>(b.pairs[0]), global<const int>(b.partials), params,
                         global<LbvhNode>(b.hierarchy));
        launch(k.level_write);
    }
    for (int level = levels - 1; level >= 0; --level) {
        bind_kernel_args(cl_, k.summarize_level, level, global<const LbvhLevel>(b.levels),
                         global<const LbvhNode>(b.hierarchy), global<const int>(b.ids),
                         global<const Aabb>(b.boxes), global<const Aabb>(b.root_box), params,
                         global<LbvhSummary>(b.summaries), global<int>(b.sizes));
        launch(k.summarize_level);
    }
}

void LbvhBuilder::launch_emit(int n) {
    const LbvhBuffers& b = buffers_;
    Kernels& k = kernels_;
    const int levels = level_limit(n);
    for (int level = 0; level < levels; ++level) {
        bind_kernel_args(cl_, k.place_level, level, global<const LbvhLevel>(b.levels),
                         global<const LbvhNode>(b.hierarchy),
                         global<const LbvhSummary>(b.summaries), global<const int>(b.sizes),
                         global<cl_int2>(b.placements));
        launch(k.place_level);
    }
    bind_kernel_args(cl_, k.emit_nodes, global<const LbvhTotals>(b.totals),
                     global<const LbvhNode>(b.hierarchy), global<const LbvhSummary>(b.summaries),
                     global<const cl_int2>(b.placements), global<BvhNode>(b.nodes));
    launch(k.emit_nodes);
}

DeviceBvh LbvhBuilder::build(const DeviceTriangles& input) {
    const auto start = std::chrono::steady_clock::now();
    const int n = input.count;
    launches_.clear();
    timings_ = {};
    timings_.on_device = true;
    if (n > buffers_.triangles) buffers_ = LbvhBuffers(cl_, n, level_limit(n), shape_);
    last_ = {buffers_.nodes, buffers_.ids, 0, n};
    last_depth_ = 0;
    if (n == 0) return last_;

    auto& q = cl_.queue();
    const BuildParams params = settings_.to_params();
    check_cl(q.enqueueFillBuffer(buffers_.first_bad, n, 0, sizeof(cl_int)),
             "clEnqueueFillBuffer(first_bad)");
    check_cl(q.enqueueFillBuffer(buffers_.totals, 0, 0, sizeof(LbvhTotals)),
             "clEnqueueFillBuffer(lbvh totals)");
    launch_bounds(input.buffer, n);
    launch_sort(n);
    launch_hierarchy(n, params);
    launch_emit(n);

    // The build's one wait: the first bad triangle, the root's height and its tree's size.
    LbvhSummary root{};
    cl_int first_bad = 0, nodes = 0;
    check_cl(q.enqueueReadBuffer(buffers_.first_bad, CL_FALSE, 0, sizeof(cl_int), &first_bad),
             "clEnqueueReadBuffer(first_bad)");
    check_cl(q.enqueueReadBuffer(buffers_.summaries, CL_FALSE, 0, sizeof(LbvhSummary), &root),
             "clEnqueueReadBuffer(lbvh root)");
    check_cl(q.enqueueReadBuffer(buffers_.sizes, CL_TRUE, 0, sizeof(cl_int), &nodes),
             "clEnqueueReadBuffer(lbvh tree size)");
    if (first_bad < n)
        throw Error("triangle " + std::to_string(first_bad) +
                    " has a non-finite vertex (nan or inf)");
    last_.node_count = nodes;
    last_depth_ = root.height;

    for (const cl::Event& e : launches_) timings_.device_ms += event_ms(e);
    timings_.other_ms = timings_.device_ms;
    timings_.launches = static_cast<int>(launches_.size());
    timings_.levels = root.height + 1;
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return last_;
}

std::vector<int> LbvhBuilder::last_level_nodes() {
    if (last_.triangles == 0) return {};
    std::vector<LbvhLevel> levels(static_cast<std::size_t>(level_limit(last_.triangles)));
    check_cl(cl_.queue().enqueueReadBuffer(buffers_.levels, CL_TRUE, 0,
                                           levels.size() * sizeof(LbvhLevel), levels.data()),
             "clEnqueueReadBuffer(lbvh levels)");
    std::vector<int> nodes;
    for (const LbvhLevel& level : levels) nodes.push_back(level.count);
    return nodes;
}

TreeStats LbvhBuilder::last_tree_stats() { return stats_.of(last_, settings_, last_depth_); }

}  // namespace reel
