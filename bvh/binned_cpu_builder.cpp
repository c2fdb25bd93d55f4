#include "bvh/binned_cpu_builder.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <numeric>

#include "kernels/shared/aabb.h"
#include "kernels/shared/sah.h"
#include "kernels/shared/subtree.h"

namespace reel {
namespace {

struct NodeBins {
    std::vector<Bin> bins;  // 3 * nbins, axis-major, as the kernels lay them out
    BinHeader ids{INT_MAX, INT_MIN, 0, 0};
};

NodeBins bin_node(const std::vector<Aabb>& boxes, const std::uint32_t* indices, int count,
                  const Aabb& centroids, int nbins) {
    NodeBins nb;
    nb.bins.assign(3 * nbins, bin_empty());
    const f32x4 lo = centroids.lo;
    const float scale[3] = {bin_scale(lo.x, centroids.hi.x, nbins),
                            bin_scale(lo.y, centroids.hi.y, nbins),
                            bin_scale(lo.z, centroids.hi.z, nbins)};
    const float origin[3] = {lo.x, lo.y, lo.z};
    for (int k = 0; k < count; ++k) {
        const std::uint32_t id = indices[k];
        const Aabb& box = boxes[id];
        const f32x4 c = aabb_centroid(box);
        const float cc[3] = {c.x, c.y, c.z};
        for (int axis = 0; axis < 3; ++axis) {
            Bin& bin =
                nb.bins[axis * nbins + bin_index(cc[axis], origin[axis], scale[axis], nbins)];
            bin.box = aabb_union(bin.box, box);
            bin.count += 1;
        }
        nb.ids.id_lo = std::min(nb.ids.id_lo, static_cast<i32>(id));
        nb.ids.id_hi = std::max(nb.ids.id_hi, static_cast<i32>(id));
    }
    return nb;
}

}  // namespace

BinnedCpuBuilder::BinnedCpuBuilder(const BuildSettings& settings) : settings_(settings) {
    settings_.validate();
}

Bvh BinnedCpuBuilder::build(std::span<const Triangle> triangles) {
    const auto start = std::chrono::steady_clock::now();
    require_finite(triangles);
    timings_ = {};
    const int n = static_cast<int>(triangles.size());
    Bvh bvh;
    if (n == 0) return bvh;

    std::vector<Aabb> boxes(n);
    Aabb root_centroids = aabb_empty();
    for (int i = 0; i < n; ++i) {
        boxes[i] = triangle_bounds(triangles[i]);
        root_centroids = aabb_grow_point(root_centroids, aabb_centroid(boxes[i]));
    }
    bvh.tri_indices.resize(n);
    std::iota(bvh.tri_indices.begin(), bvh.tri_indices.end(), 0u);
    bvh.nodes.resize(1);

    const BuildParams params = settings_.to_params();
    auto make_leaf = [&](int node, int begin, int count) {
        bvh.nodes[node].left_or_first = begin;
        bvh.nodes[node].count = count;
        std::sort(bvh.tri_indices.begin() + begin, bvh.tri_indices.begin() + begin + count);
    };

    // A small node's whole subtree (kernels/shared/subtree.h), as the device's small stage
    // builds it: its root at the node, the rest appended in the subtree's own order.
    std::vector<Aabb> ref_boxes;
    std::vector<i32> ref_ids;
    std::vector<u32> ref_bins_of;
    std::vector<BvhNode> scratch;
    std::vector<Bin> bins(3 * std::max(settings_.bins, settings_.top_bins));
    auto build_small = [&](const BuildTask& t) {
        ref_boxes.resize(t.count);
        ref_ids.resize(t.count);
        ref_bins_of.resize(t.count);
        scratch.resize(2 * static_cast<std::size_t>(t.count));
        for (int k = 0; k < t.count; ++k) {
            ref_ids[k] = static_cast<i32>(bvh.tri_indices[t.begin + k]);
            ref_boxes[k] = boxes[ref_ids[k]];
        }
        // tri_indices holds std::uint32_t; i32 is its signed counterpart, which may alias it.
        i32* leaf_ids = reinterpret_cast<i32*>(bvh.tri_indices.data() + t.begin);
        i32 deepest = 0;  // tree_stats() finds the depth on the host
        const int used = build_subtree(ref_boxes.data(), ref_ids.data(), ref_bins_of.data(),
                                       t.count, t.centroids, t.depth, t.begin, params,
                                       scratch.data(), leaf_ids, bins.data(), &deepest);
        const int base = static_cast<int>(bvh.nodes.size());
        bvh.nodes.resize(base + used - 1);
        for (int j = 0; j < used; ++j) {
            BvhNode node = scratch[j];
            if (node.count == 0) node.left_or_first = base + node.left_or_first - 1;
            bvh.nodes[j == 0 ? t.node : base + j - 1] = node;
        }
    };

    // The device's numbering: level order, tasks in order, children as adjacent pairs; a
    // child under small_threshold triangles is a subtree, and every subtree's nodes but its
    // root follow all the levels' nodes, subtrees in the order they were made.
    const BuildTask root{0, 0, n, 0, root_centroids};
    std::vector<BuildTask> tasks, next, subtrees;
    (n < settings_.small_threshold ? subtrees : tasks).push_back(root);
    for (; !tasks.empty(); ++timings_.levels) {
        next.clear();
        for (const BuildTask& t : tasks) {
            std::uint32_t* range = bvh.tri_indices.data() + t.begin;
            const int nbins = bins_for_count(t.count, params);
            const NodeBins nb = bin_node(boxes, range, t.count, t.centroids, nbins);
            const Aabb box = bins_total_box(nb.bins.data(), nbins);
            set_node_box(bvh.nodes[t.node], box);
            const SplitDecision d = choose_split(nb.bins.data(), nbins, nb.ids, box, t.centroids,
                                                 t.count, t.depth, params);
            if (d.mode == REEL_SPLIT_LEAF) {
                make_leaf(t.node, t.begin, t.count);
                continue;
            }
            const float lo = f32x4_axis(t.centroids.lo, d.axis);
            const float scale = bin_scale(lo, f32x4_axis(t.centroids.hi, d.axis), nbins);
            const auto mid = std::partition(range, range + t.count, [&](std::uint32_t id) {
                return goes_left(d, aabb_centroid(boxes[id]), static_cast<i32>(id), lo, scale,
                                 nbins) != 0;
            });
            const int nl = static_cast<int>(mid - range);
            // The children's centroid bounds, as the device's partition gathers them (bins
            // keep none); an index split's children keep the node's.
            Aabb child_centroids[2] = {t.centroids, t.centroids};
            if (d.mode == REEL_SPLIT_SAH) {
                child_centroids[0] = child_centroids[1] = aabb_empty();
                for (int k = 0; k < t.count; ++k) {
                    Aabb& side = child_centroids[k < nl ? 0 : 1];
                    side = aabb_grow_point(side, aabb_centroid(boxes[range[k]]));
                }
            }
            const int pair = static_cast<int>(bvh.nodes.size());
            bvh.nodes[t.node].left_or_first = pair;
            bvh.nodes[t.node].count = 0;
            bvh.nodes.resize(pair + 2);
            const int begins[2] = {t.begin, t.begin + nl};
            const int counts[2] = {nl, t.count - nl};
            for (int side = 0; side < 2; ++side) {
                const i32 kind = child_kind(counts[side], params);
                if (kind == REEL_CHILD_LEAF) {
                    Aabb leaf_box = aabb_empty();
                    for (int k = 0; k < counts[side]; ++k)
                        leaf_box = aabb_union(leaf_box, boxes[bvh.tri_indices[begins[side] + k]]);
                    set_node_box(bvh.nodes[pair + side], leaf_box);
                    make_leaf(pair + side, begins[side], counts[side]);
                    continue;
                }
                const BuildTask child{pair + side, begins[side], counts[side], t.depth + 1,
                                      child_centroids[side]};
                (kind == REEL_CHILD_SUBTREE ? subtrees : next).push_back(child);
            }
        }
        std::swap(tasks, next);
    }
    for (const BuildTask& t : subtrees) build_small(t);
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace reel
