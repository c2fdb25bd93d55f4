#include "bvh/gpu_launch_shape.h"

#include <algorithm>

#include "kernels/host/error.h"
#include "kernels/shared/bin.h"
#include "kernels/shared/build_types.h"

namespace reel {
namespace {

// Local memory left to a kernel's other arrays beside its bin rows or planning scratch.
constexpr long long kSpareLocalBytes = 4096;
// A planning group's local memory: PlanScratch keeps three ints per child, two children a
// task (kernels/build/plan.h), and the scan buffer one int8 per work-item.
constexpr long long kPlanScratchBytesPerTask = 2 * 3 * sizeof(i32);
constexpr long long kPlanScanBytesPerWorkItem = sizeof(PlanCounts);  // its int8 lanes
// Bounds groups per PoCL thread (one per compute unit), and at least this many in all.
constexpr int kBoundsGroupsPerCore = 4;
constexpr int kMinBoundsGroups = 4;

}  // namespace

GpuLaunchShape GpuLaunchShape::for_device(const DeviceDescription& device, int bins_max,
                                          int subtree_bins_max) {
    GpuLaunchShape shape;
    const int subtree_bins = subtree_bins_max > 0 ? subtree_bins_max : bins_max;
    if (device.is_gpu) {
        // The paper's shape: ~512 triangles per group, coalesced loads, and one set of bins
        // per group in local memory updated with local atomics, which GPUs execute in
        // hardware (PoCL calls them out of line, far slower: kernels/NOTES.md).
        shape.wg_large_medium = 64;
        shape.wg_small = 32;
        shape.shared_bin_atomics = true;
        shape.wg_plan = 256;
        shape.plan_tasks_per_group = 256;  // one task per work-item
        shape.tris_per_group_large = 512;
        shape.tris_per_group_medium = 512;
        shape.bounds_groups = 1024;
        shape.strided_loops = true;
        shape.overlap_levels = true;
    } else {
        // PoCL runs a group's work-items one after another on one thread, so extra
        // work-items add nothing but bin merges (wg * 3 * bins per group); a small node is
        // best served by a single work-item. (The measurements behind this shape:
        // kernels/NOTES.md, "The CPU launch shape".)
        shape.wg_large_medium = 4;
        shape.wg_small = 1;
        // tris_per_group_medium is the default large_threshold: every medium node is one
        // group's, which splits and partitions it at once from its bins in local memory
        // (kernels/build/bin_pass.h).
        // plan_tasks_per_group stays at 4096, so that a level of up to 4096 tasks is emitted
        // and planned in one launch (emit_level).
        // Two to eight groups per core keep every PoCL thread busy (kernels/NOTES.md).
        shape.bounds_groups = std::max(
            kMinBoundsGroups, kBoundsGroupsPerCore * static_cast<int>(device.compute_units));
    }
    // Every work-item of a binning group owns a row of 3 * bins_max bins in local memory
    // (kernels/build/binning.h), beside the kernels' other local arrays. A GPU's
    // 48 KiB thus holds two 64-bin rows: correct, but far from the paper's occupancy.
    // With shared atomics a group needs one row whatever its size.
    auto rows_of = [&](int bins) {
        const long long row_bytes = 3LL * bins * static_cast<long long>(sizeof(Bin));
        return std::max<long long>(
            1, (static_cast<long long>(device.local_mem_bytes) - kSpareLocalBytes) / row_bytes);
    };
    if (!shape.shared_bin_atomics)
        shape.wg_large_medium =
            static_cast<int>(std::min<long long>(shape.wg_large_medium, rows_of(bins_max)));
    // Every small-stage work-item builds its subtree over a row of its own, shared atomics or
    // not (kernels/build/small_stage.h): halve the group, a GPU's warp multiple, until they fit.
    while (shape.wg_small > 1 && shape.wg_small > rows_of(subtree_bins)) shape.wg_small /= 2;
    // A planning group's scratch and scan buffer: halve its tasks until they fit with local
    // memory to spare, down to one task per work-item.
    auto plan_bytes = [&] {
        return kPlanScratchBytesPerTask * shape.plan_tasks_per_group +
               kPlanScanBytesPerWorkItem * shape.wg_plan + kSpareLocalBytes;
    };
    while (shape.plan_tasks_per_group > shape.wg_plan &&
           plan_bytes() > static_cast<long long>(device.local_mem_bytes))
        shape.plan_tasks_per_group /= 2;
    return shape;
}

std::string GpuLaunchShape::defines(int bins_max) const {
    std::string d = "-D REEL_BINS_MAX=" + std::to_string(bins_max) +
                    " -D REEL_WG_LM=" + std::to_string(wg_large_medium) +
                    " -D REEL_WG_SMALL=" + std::to_string(wg_small) +
                    " -D REEL_WG_PLAN=" + std::to_string(wg_plan) +
                    " -D REEL_TPG_LARGE=" + std::to_string(tris_per_group_large) +
                    " -D REEL_TPG_MEDIUM=" + std::to_string(tris_per_group_medium) +
                    " -D REEL_REDUCE_FANIN=" + std::to_string(reduce_fanin) +
                    " -D REEL_PLAN_TASKS=" + std::to_string(plan_tasks_per_group);
    if (strided_loops) d += " -D REEL_STRIDED_LOOPS";
    if (shared_bin_atomics) d += " -D REEL_BIN_SHARED_ATOMICS";
    return d;
}

std::optional<bool> overlap_levels_override(const char* value) {
    if (value == nullptr) return std::nullopt;
    const std::string v(value);
    if (v == "0" || v == "1") return v == "1";
    throw Error("REEL_OVERLAP_LEVELS must be 0 or 1 (got '" + v + "')");
}

}  // namespace reel
