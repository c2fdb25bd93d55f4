#include "renderer/trace/wide_layout.h"

#include <algorithm>
#include <cstddef>
#include <type_traits>

#include "bvh/ceil_div.h"
#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"
#include "kernels/shared/wide_node.h"

namespace reel {
namespace {

static_assert(std::is_trivially_copyable_v<WideNode>);
static_assert(offsetof(WideNode, child) == 192 && offsetof(WideNode, count) == 224);

constexpr const char* kProgram = "trace/collapse.cl";
constexpr int kGroupSize = 64;  // REEL_WG_COLLAPSE
// A level's work-items take at least this many queued nodes each: levels near the root are
// a handful of nodes, where one group (one PoCL thread) and no idle launches is cheapest.
constexpr int kNodesPerItem = 4;
// At most this many groups per level launch; it also sizes the per-item counts that
// collapse_emit scans. The two big levels of a 1M-triangle tree (30-40K nodes) then give each
// work-item a few nodes and PoCL's threads many groups to share: 256 measured 1.06-1.08x faster
// layouts there than 64 and 1.03x than 128 (512: the same as 256); smaller trees never
// reach 64 groups.
constexpr int kMaxGroups = 256;

}  // namespace

WideLayout::WideLayout(ClContext& cl)
    : cl_(cl),
      plan_(cl.kernel(kProgram, "collapse_plan")),
      emit_(cl.kernel(kProgram, "collapse_emit")),
      item_inner_(cl.buffer(kMaxGroups * kGroupSize * sizeof(cl_int))),
      group_inner_(cl.buffer(kMaxGroups * sizeof(cl_int))),
      next_size_(cl.buffer(sizeof(cl_int))) {}

void WideLayout::reserve(int node_count) {
    // A wide node either opens REEL_WIDE - 1 inner binary nodes (its own root among them)
    // or stops because all its candidates are leaves, so it has at least two leaf children;
    // the opened sets of different nodes are disjoint. So there are at most inner / 7 of the
    // first kind and leaves / 2 of the second (+ slack for a leaf root and rounding).
    const int inner = node_count / 2, leaves = node_count - inner;
    const int capacity = inner / (REEL_WIDE - 1) + leaves / 2 + 2;
    if (capacity > node_capacity_) {
        for (cl::Buffer& q : queues_) q = cl_.buffer(capacity * sizeof(cl_int));
        sets_ = cl_.buffer(static_cast<std::size_t>(capacity) * REEL_WIDE * sizeof(cl_int));
        result_.nodes = cl_.buffer(static_cast<std::size_t>(capacity) * sizeof(WideNode));
        node_capacity_ = capacity;
    }
}

const DeviceWideBvh& WideLayout::convert(const DeviceBvh& bvh) {
    last_ms_ = 0;
    last_levels_ = 0;
    result_.node_count = 0;
    if (bvh.triangles == 0 || bvh.node_count == 0) return result_;
    if (bvh.triangles >= REEL_WIDE_MAX_TRIANGLES)
        throw Error("tracer: " + std::to_string(bvh.triangles) +
                    " triangles; the wide trace layout encodes leaves for fewer than " +
                    std::to_string(REEL_WIDE_MAX_TRIANGLES));
    reserve(bvh.node_count);
    auto& q = cl_.queue();
    std::vector<cl::Event> events;

    const cl_int root = 0;
    check_cl(q.enqueueFillBuffer(queues_[0], root, 0, sizeof root),
             "clEnqueueFillBuffer(collapse queue)");
    int level_base = 0, size = 1, current = 0;
    while (size > 0) {
        const int next_base = level_base + size;
        if (next_base > node_capacity_)
            throw InternalError("wide layout: more wide nodes than the binary tree of " +
                                std::to_string(bvh.node_count) + " nodes can give (not a tree?)");
        const int groups =
            std::clamp(static_cast<int>(ceil_div(size, kGroupSize * kNodesPerItem)), 1, kMaxGroups);
        const std::size_t items = static_cast<std::size_t>(groups) * kGroupSize;
        bind_kernel_args(cl_, plan_, static_cast<cl_int>(size), static_cast<cl_int>(level_base),
                         global<const cl_int>(queues_[current]), global<const BvhNode>(bvh.nodes),
                         global<WideNode>(result_.nodes), global<cl_int8>(sets_),
                         global<cl_int>(item_inner_), global<cl_int>(group_inner_));
        events.push_back(launch_kernel(q, plan_, items, kGroupSize));
        bind_kernel_args(cl_, emit_, static_cast<cl_int>(size), static_cast<cl_int>(level_base),
                         static_cast<cl_int>(next_base), static_cast<cl_int>(node_capacity_),
                         global<const cl_int8>(sets_), global<const cl_int>(item_inner_),
                         global<const cl_int>(group_inner_), global<WideNode>(result_.nodes),
                         global<cl_int>(queues_[1 - current]), global<cl_int>(next_size_));
        events.push_back(launch_kernel(q, emit_, items, kGroupSize));
        cl_int next = 0;
        check_cl(q.enqueueReadBuffer(next_size_, CL_TRUE, 0, sizeof next, &next),
                 "clEnqueueReadBuffer(collapse level size)");
        level_base = next_base;
        size = next;
        current = 1 - current;
        ++last_levels_;
    }
    result_.node_count = level_base;
    for (const cl::Event& e : events) last_ms_ += event_ms(e);
    return result_;
}

}  // namespace reel
