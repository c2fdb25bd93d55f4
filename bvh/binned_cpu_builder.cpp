#include "bvh/binned_cpu_builder.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "kernels/shared/aabb.h"
#include "kernels/shared/bin_mapping.h"
#include "kernels/shared/sah.h"
#include "kernels/shared/subtree.h"

namespace reel {
namespace {

struct NodeBins {
    std::vector<Bin> bins;  // 3 * nbins, axis-major, as the kernels lay them out
    IdRange ids = id_range_empty();
};

// The device's binning of one node (kernels/build/binning.h, kernels/shared/subtree.h),
// through the same mapping, bin update and id range (kernels/shared/bin.h, bin_mapping.h).
NodeBins bin_node(const std::vector<Aabb>& boxes, const std::uint32_t* indices, int count,
                  const Aabb& centroids, int nbins) {
    NodeBins nb;
    nb.bins.assign(3 * nbins, bin_empty());
    const BinMapping m = bin_mapping_for(centroids, nbins);
    for (int k = 0; k < count; ++k) {
        const std::uint32_t id = indices[k];
        const Aabb& box = boxes[id];
        const BinIndex3 b = bin_index3(aabb_centroid(box), m.lo, m.scale, nbins);
        bin_add_box(&nb.bins[bin_slot(0, b.x, nbins)], box);
        bin_add_box(&nb.bins[bin_slot(1, b.y, nbins)], box);
        bin_add_box(&nb.bins[bin_slot(2, b.z, nbins)], box);
        nb.ids = id_range_add(nb.ids, static_cast<i32>(id));
    }
    return nb;
}

// One build's state: the triangles' boxes, the tree so far and the small stage's scratch.
class BinnedCpuBuild {
  public:
    BinnedCpuBuild(std::span<const Triangle> triangles, const BuildSettings& settings)
        : settings_(settings), params_(settings.to_params()), boxes_(triangles.size()) {
        const int n = static_cast<int>(triangles.size());
        root_centroids_ = aabb_empty();
        for (int i = 0; i < n; ++i) {
            boxes_[i] = triangle_bounds(triangles[i]);
            root_centroids_ = aabb_grow_point(root_centroids_, aabb_centroid(boxes_[i]));
        }
        bvh_.tri_indices.resize(n);
        std::iota(bvh_.tri_indices.begin(), bvh_.tri_indices.end(), 0u);
        bvh_.nodes.resize(1);
        bins_.resize(3 * std::max(settings.bins, settings.top_bins));
    }

    // The device's numbering: level order, tasks in order, children as adjacent pairs; a
    // child under small_threshold triangles is a subtree, and every subtree's nodes but its
    // root follow all the levels' nodes, subtrees in the order they were made.
    Bvh run(int& levels) {
        const int n = static_cast<int>(boxes_.size());
        const BuildTask root{0, 0, n, 0, root_centroids_};
        std::vector<BuildTask> tasks, next;
        (n < settings_.small_threshold ? subtrees_ : tasks).push_back(root);
        for (; !tasks.empty(); ++levels) {
            next.clear();
            for (const BuildTask& t : tasks) split(t, next);
            std::swap(tasks, next);
        }
        for (const BuildTask& t : subtrees_) build_small(t);
        return std::move(bvh_);
    }

  private:
    void make_leaf(int node, int begin, int count) {
        bvh_.nodes[node].left_or_first = begin;
        bvh_.nodes[node].count = count;
        std::sort(bvh_.tri_indices.begin() + begin, bvh_.tri_indices.begin() + begin + count);
    }

    // One task of a level: binned, split by choose_split() and partitioned, its children
    // made leaves, subtrees or tasks of `next` as the device's emission makes them.
    void split(const BuildTask& t, std::vector<BuildTask>& next) {
        std::uint32_t* range = bvh_.tri_indices.data() + t.begin;
        const int nbins = bins_for_count(t.count, params_);
        const NodeBins nb = bin_node(boxes_, range, t.count, t.centroids, nbins);
        const Aabb box = bins_total_box(nb.bins.data(), nbins);
        set_node_box(bvh_.nodes[t.node], box);
        const SplitDecision d = choose_split(nb.bins.data(), nbins, nb.ids, box, t.centroids,
                                             t.count, t.depth, params_);
        if (d.mode == REEL_SPLIT_LEAF) {
            make_leaf(t.node, t.begin, t.count);
            return;
        }
        const float lo = f32x4_axis(t.centroids.lo, d.axis);
        const float scale = bin_scale(lo, f32x4_axis(t.centroids.hi, d.axis), nbins);
        const auto mid = std::partition(range, range + t.count, [&](std::uint32_t id) {
            return goes_left(d, aabb_centroid(boxes_[id]), static_cast<i32>(id), lo, scale,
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
                side = aabb_grow_point(side, aabb_centroid(boxes_[range[k]]));
            }
        }
        const int pair = static_cast<int>(bvh_.nodes.size());
        bvh_.nodes[t.node].left_or_first = pair;
        bvh_.nodes[t.node].count = 0;
        bvh_.nodes.resize(pair + 2);
        const int begins[2] = {t.begin, t.begin + nl};
        const int counts[2] = {nl, t.count - nl};
        for (int side = 0; side < 2; ++side) {
            const i32 kind = child_kind(counts[side], params_);
            if (kind == REEL_CHILD_LEAF) {
                Aabb leaf_box = aabb_empty();
                for (int k = 0; k < counts[side]; ++k)
                    leaf_box = aabb_union(leaf_box, boxes_[bvh_.tri_indices[begins[side] + k]]);
                set_node_box(bvh_.nodes[pair + side], leaf_box);
                make_leaf(pair + side, begins[side], counts[side]);
                continue;
            }
            const BuildTask child{pair + side, begins[side], counts[side], t.depth + 1,
                                  child_centroids[side]};
            (kind == REEL_CHILD_SUBTREE ? subtrees_ : next).push_back(child);
        }
    }

    // A small node's whole subtree (kernels/shared/subtree.h), as the device's small stage
    // builds it: its root at the node, the rest appended in the subtree's own order.
    void build_small(const BuildTask& t) {
        ref_boxes_.resize(t.count);
        ref_ids_.resize(t.count);
        ref_bins_of_.resize(t.count);
        scratch_.resize(2 * static_cast<std::size_t>(t.count));
        for (int k = 0; k < t.count; ++k) {
            ref_ids_[k] = static_cast<i32>(bvh_.tri_indices[t.begin + k]);
            ref_boxes_[k] = boxes_[ref_ids_[k]];
        }
        // tri_indices holds std::uint32_t; i32 is its signed counterpart, which may alias it.
        i32* leaf_ids = reinterpret_cast<i32*>(bvh_.tri_indices.data() + t.begin);
        i32 deepest = 0;  // tree_stats() finds the depth on the host
        const int used = build_subtree(ref_boxes_.data(), ref_ids_.data(), ref_bins_of_.data(),
                                       t.count, t.centroids, t.depth, t.begin, params_,
                                       scratch_.data(), leaf_ids, bins_.data(), &deepest);
        const int base = static_cast<int>(bvh_.nodes.size());
        bvh_.nodes.resize(base + used - 1);
        for (int j = 0; j < used; ++j) {
            BvhNode node = scratch_[j];
            if (node.count == 0) node.left_or_first = base + node.left_or_first - 1;
            bvh_.nodes[j == 0 ? t.node : base + j - 1] = node;
        }
    }

    const BuildSettings& settings_;
    const BuildParams params_;
    std::vector<Aabb> boxes_;
    Aabb root_centroids_;
    Bvh bvh_;
    std::vector<BuildTask> subtrees_;
    // The small stage's copies of a subtree's boxes, ids and bins, its nodes, and its bins.
    std::vector<Aabb> ref_boxes_;
    std::vector<i32> ref_ids_;
    std::vector<u32> ref_bins_of_;
    std::vector<BvhNode> scratch_;
    std::vector<Bin> bins_;
};

}  // namespace

BinnedCpuBuilder::BinnedCpuBuilder(const BuildSettings& settings) : settings_(settings) {
    settings_.validate();
}

Bvh BinnedCpuBuilder::build(std::span<const Triangle> triangles) {
    const auto start = std::chrono::steady_clock::now();
    require_finite(triangles);
    timings_ = {};
    if (triangles.empty()) return {};
    Bvh bvh = BinnedCpuBuild(triangles, settings_).run(timings_.levels);
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace reel
