#include "bvh/sweep_builder.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "kernels/host/error.h"
#include "kernels/shared/aabb.h"

namespace reel {
namespace {

// A box indexable by axis, merged with fmin/fmax (exact, so node boxes equal the unions that
// validate() recomputes, bit for bit).
struct Box {
    float lo[3], hi[3];

    static Box empty() {
        const float inf = std::numeric_limits<float>::infinity();
        return Box{{inf, inf, inf}, {-inf, -inf, -inf}};
    }
    static Box of(const Aabb& b) { return Box{{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}}; }
    void grow(const Box& b) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::fmin(lo[a], b.lo[a]);
            hi[a] = std::fmax(hi[a], b.hi[a]);
        }
    }
};

// Half the surface area (only ratios enter the cost), in double: float products of extents
// overflow near 1e19 and underflow near 1e-19, and the sums of N * area would lose precision.
double half_area(const Box& b) {
    const double dx = static_cast<double>(b.hi[0]) - b.lo[0];
    const double dy = static_cast<double>(b.hi[1]) - b.lo[1];
    const double dz = static_cast<double>(b.hi[2]) - b.lo[2];
    return dx * dy + dy * dz + dz * dx;
}

class SweepBuild {
  public:
    SweepBuild(std::span<const Triangle> triangles, const BuildSettings& settings);
    Bvh run();

  private:
    struct Task {
        std::uint32_t node;
        std::uint32_t begin, end;  // range of every order_[axis]
        int depth;
    };
    // The left child is the first left_count triangles of order_[axis]; 0 means "leaf".
    struct Split {
        int axis = 0;
        std::uint32_t left_count = 0;
    };

    Split choose_split(const Task& task, const Box& box);
    void partition(const Task& task, const Split& split);

    const BuildSettings& settings_;
    std::uint32_t count_;
    std::vector<Box> boxes_;                           // triangle_bounds() per triangle
    std::vector<std::array<float, 3>> centroids_;      // aabb_centroid() of those boxes
    std::array<std::vector<std::uint32_t>, 3> order_;  // per axis: ids by (centroid, id)
    std::vector<std::uint8_t> goes_left_;              // per triangle, during one partition
    std::vector<std::uint32_t> scratch_;               // right side of a stable partition
    std::vector<double> right_area_;                   // suffix areas of one sweep
};

SweepBuild::SweepBuild(std::span<const Triangle> triangles, const BuildSettings& settings)
    : settings_(settings), count_(static_cast<std::uint32_t>(triangles.size())) {
    boxes_.resize(count_);
    centroids_.resize(count_);
    for (std::uint32_t i = 0; i < count_; ++i) {
        const Aabb b = triangle_bounds(triangles[i]);
        const f32x4 c = aabb_centroid(b);
        boxes_[i] = Box::of(b);
        centroids_[i] = {c.x, c.y, c.z};
    }
    // Sort once per axis; stable partitions keep every node's three ranges sorted, so each tree
    // level costs O(N) after this O(N log N) step. Ties (equal centroids, -0 == +0 included)
    // are ordered by id, which makes the build deterministic.
    std::vector<std::pair<float, std::uint32_t>> keys(count_);
    for (int axis = 0; axis < 3; ++axis) {
        for (std::uint32_t i = 0; i < count_; ++i) keys[i] = {centroids_[i][axis], i};
        std::sort(keys.begin(), keys.end());
        order_[axis].resize(count_);
        for (std::uint32_t i = 0; i < count_; ++i) order_[axis][i] = keys[i].second;
    }
    goes_left_.resize(count_);
    scratch_.resize(count_);
    right_area_.resize(count_);
}

SweepBuild::Split SweepBuild::choose_split(const Task& task, const Box& box) {
    const std::uint32_t n = task.end - task.begin;
    // The depth cap: a node at max_depth - 1 is a leaf of whatever it holds.
    if (n <= static_cast<std::uint32_t>(settings_.leaf_size) ||
        task.depth >= settings_.max_depth - 1)
        return {};

    // Minimise A_L * N_L + A_R * N_R over every position of every axis. Strict < keeps the
    // first minimum: lowest axis, then lowest position.
    double best_sum = std::numeric_limits<double>::infinity();
    Split best;
    for (int axis = 0; axis < 3; ++axis) {
        const std::uint32_t* ids = order_[axis].data() + task.begin;
        Box acc = Box::empty();
        for (std::uint32_t k = n - 1; k >= 1; --k) {
            acc.grow(boxes_[ids[k]]);
            right_area_[k] = half_area(acc);
        }
        acc = Box::empty();
        for (std::uint32_t k = 1; k < n; ++k) {
            acc.grow(boxes_[ids[k - 1]]);
            const double sum = half_area(acc) * k + right_area_[k] * (n - k);
            if (sum < best_sum) {
                best_sum = sum;
                best = {axis, k};
            }
        }
    }

    // Split cost K_T + K_I * sum / A_P against leaf cost K_I * N, both multiplied by A_P so
    // that a zero-area node (every triangle on one point) needs no division: there both are
    // 0 and the split never wins.
    const double parent_area = half_area(box);
    const double split_cost =
        settings_.k_traversal * parent_area + settings_.k_intersect * best_sum;
    const double leaf_cost = settings_.k_intersect * static_cast<double>(n) * parent_area;
    if (split_cost < leaf_cost) return best;
    if (n <= static_cast<std::uint32_t>(settings_.max_leaf_size)) return {};

    // Too big for a leaf and SAH sees no gain: object median along the largest centroid extent.
    // Equal centroids sit in id order, so a degenerate node splits by id.
    Split median{0, n / 2};
    double widest = -1.0;
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<std::uint32_t>& ids = order_[axis];
        const double extent = static_cast<double>(centroids_[ids[task.end - 1]][axis]) -
                              centroids_[ids[task.begin]][axis];
        if (extent > widest) {
            widest = extent;
            median.axis = axis;
        }
    }
    return median;
}

void SweepBuild::partition(const Task& task, const Split& split) {
    const std::uint32_t mid = task.begin + split.left_count;
    const std::vector<std::uint32_t>& chosen = order_[split.axis];
    for (std::uint32_t k = task.begin; k < task.end; ++k) goes_left_[chosen[k]] = k < mid;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == split.axis) continue;  // already split at mid
        std::uint32_t* ids = order_[axis].data();
        std::uint32_t left = task.begin, right = 0;
        for (std::uint32_t k = task.begin; k < task.end; ++k) {
            const std::uint32_t id = ids[k];
            if (goes_left_[id])
                ids[left++] = id;  // left <= k: never overwrites an unread id
            else
                scratch_[right++] = id;
        }
        std::copy(scratch_.begin(), scratch_.begin() + right, ids + left);
    }
}

Bvh SweepBuild::run() {
    Bvh bvh;
    if (count_ == 0) return bvh;
    bvh.nodes.reserve(2 * static_cast<std::size_t>(count_) - 1);
    bvh.nodes.push_back(BvhNode{});
    std::vector<Task> stack{{0, 0, count_, 0}};
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        Box box = Box::empty();
        for (std::uint32_t k = task.begin; k < task.end; ++k) box.grow(boxes_[order_[0][k]]);
        const Split split = choose_split(task, box);

        BvhNode node{box.lo[0], box.lo[1], box.lo[2], 0, box.hi[0], box.hi[1], box.hi[2], 0};
        if (split.left_count == 0) {
            node.left_or_first = static_cast<i32>(task.begin);
            node.count = static_cast<i32>(task.end - task.begin);
        } else {
            partition(task, split);
            const auto left = static_cast<std::uint32_t>(bvh.nodes.size());
            bvh.nodes.resize(bvh.nodes.size() + 2);
            node.left_or_first = static_cast<i32>(left);
            const std::uint32_t mid = task.begin + split.left_count;
            stack.push_back({left + 1, mid, task.end, task.depth + 1});
            stack.push_back({left, task.begin, mid, task.depth + 1});
        }
        bvh.nodes[task.node] = node;
    }
    // Every leaf's range holds the same ids in all three orders; any one is the index array.
    bvh.tri_indices = std::move(order_[0]);
    return bvh;
}

}  // namespace

SweepBuilder::SweepBuilder(const BuildSettings& settings) : settings_(settings) {
    settings_.validate();
}

Bvh SweepBuilder::build(std::span<const Triangle> triangles) {
    const auto start = std::chrono::steady_clock::now();
    require_finite(triangles);
    // Node indices are i32 and a tree of N triangles has up to 2N - 1 nodes.
    if (triangles.size() > static_cast<std::size_t>(std::numeric_limits<i32>::max()) / 2)
        throw Error("sweep: " + std::to_string(triangles.size()) +
                    " triangles are more than a Bvh can index");
    Bvh bvh = SweepBuild(triangles, settings_).run();
    timings_ = BuildTimings{};
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace reel
