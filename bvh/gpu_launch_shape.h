#pragma once
// How the device builder maps work onto a device: work-group sizes and triangles per group
// for each stage. These become -D switches of kernels/build/gpu_builder.cl.

#include <optional>
#include <string>

#include "kernels/host/device_choice.h"

namespace reel {

struct GpuLaunchShape {
    int wg_large_medium = 4;            // work-items per group in the large and medium stages
    int wg_small = 1;                   // work-items per group in the small stage (one node each)
    int wg_plan = 64;                   // planning/emission groups and the leaf pass
    int plan_tasks_per_group = 4096;    // a level's tasks emitted and planned by one group
    int tris_per_group_large = 16384;   // slice of a large node binned by one group
    int tris_per_group_medium = 32768;  // slice of a medium node binned by one group
    int reduce_fanin = 64;              // partials folded by one cross-group reduction group
    int bounds_groups = 16;             // groups of the per-triangle bounds pass
    bool strided_loops = false;         // GPU-style coalesced loops instead of contiguous chunks
    bool shared_bin_atomics = false;    // one bin set per group, local atomics (GPUs)
    // Queue level L + 1, sized from the counts of level L, while level L runs, instead of
    // waiting for its exact counts (bvh/level_grid.h): hides the host's round trip per level
    // where the host has cores of its own (GPUs). On a CPU device the host's waking and
    // queueing then take a core from the device's threads mid-level, which costs more than
    // the idle gap it hides (kernels/NOTES.md).
    bool overlap_levels = false;

    // CPU devices (PoCL) run a group's work-items one after another, so few work-items
    // with large contiguous slices win there: the per-work-item bins must be merged once
    // per group, and that merge costs wg * 3 * bins bin merges whatever the slice size
    // (chunked private bins are far faster there than local atomics: kernels/NOTES.md).
    // GPUs take the paper's shape: about N / 512 groups per large node, strided loops.
    // bins_max (the larger of bins and top_bins) sizes the per-work-item bin rows, and
    // subtree_bins_max (BuildSettings::subtree_bins_max(), bins_max if not given) those of the
    // small stage's work-items; group sizes shrink until those rows fit the device's local
    // memory.
    static GpuLaunchShape for_device(const DeviceDescription& device, int bins_max = 64,
                                     int subtree_bins_max = 0);

    // bins_max: the larger of BuildSettings::bins and top_bins (sizes the bin arrays).
    std::string defines(int bins_max) const;
};

// REEL_OVERLAP_LEVELS=0 or 1 overrides GpuLaunchShape::overlap_levels (to measure both on one
// device): the value of that variable, nullopt when it is unset; throws Error for anything but
// "0" and "1".
std::optional<bool> overlap_levels_override(const char* value);

}  // namespace reel
