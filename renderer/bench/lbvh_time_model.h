#pragma once
// What a Morton-order build (lbvh, bvh/lbvh_builder.h) would take on a named GPU, beside the
// paper builder's prediction (gpu_time_model.h), from what an lbvh build here counts: the
// launches of its launch plan (bvh/lbvh_launch_plan.h, as many levels as the builder queued),
// the hierarchy nodes of each level (LbvhBuilder::last_level_nodes()), its triangles and the
// BVH nodes it emitted. No GPU has run it.
//
// The launch shape predicted is NOT the one the builder has. Today every launch has a CPU's
// few groups of 8 work-items, each work-item one contiguous chunk, and the scans run serially
// in one work-item (LbvhLaunchShape): on a GPU that leaves most SMs idle, its loads uncoalesced
// and the radix sort's scan of 256 counts per work-item on one thread. The prediction is of
// the same launches (the same kernels, as many, no host wait but the one at the end) in a GPU
// shape that is not implemented:
// - every launch has the grid of the paper builder's GPU bounds pass, bounds_groups groups of
//   wg_plan work-items (modelled_gpu_shape(): 1024 x 256), fixed on the host so that a level's
//   size still need not cross to the host; each group takes a contiguous slice of the launch's
//   elements (triangles, pairs, a level's nodes; their count read on the device), its
//   work-items wg_plan consecutive elements at a time (coalesced), and a group with no element
//   exits;
// - radix_count keeps one 256-digit histogram per group in local memory, radix_scatter ranks
//   a group's pairs stably in local memory; the scans (radix_offsets over 256 counts per
//   group, level_offsets over a count per group) are device-wide single-pass scans in their
//   one launch (decoupled look-back, Merrill & Garland 2016): every count read and written
//   once.
//
// The model, with GpuSpec's assumptions (the same as the paper builder's prediction):
// - memory: each launch's bytes (below) at bandwidth_efficiency x the published bandwidth,
//   scaled by the share of the SMs that its groups with elements fill (one group per SM is
//   taken to draw 1/SMs of the bandwidth), as gpu_time_model.h scales a level's;
// - launches: launch_us per kernel of the launch plan, the levels past the tree's depth
//   included (they find no nodes);
// - planning, the split search that plans each next level: a level's level_write waits for
//   its binary searches over the sorted pairs, ceil(log2(n / the level's nodes)) dependent
//   probes (n / nodes bounds the level's mean node from above; a level of unequal nodes waits
//   for its largest), memory_latency_us each. The other launches' few round trips (the level's
//   count, then its nodes) are taken to be inside launch_us, as the paper model takes its bin
//   and partition kernels';
// - sync: the one host wait at the end, sync_us; no subtree term.
// Terms add: nothing overlaps, as each launch waits for the one before.
//
// Bytes (struct sizes from kernels/shared/), G = bounds_groups:
// - prim_bounds: the paper builder's, kBoundsBytesPerTriangle (bytes_model.h); reduce_bounds:
//   the G partial Bounds6 read and two boxes written, by one group;
// - morton_codes: per triangle its box read (32 B) and its (code, id) pair written (8 B);
// - per sort pass: radix_count reads the pairs (8 B) and writes G x 256 counts, radix_offsets
//   reads and writes them, radix_scatter reads them and the pairs and writes the pairs
//   (8 + 8 B); the last pass also writes the ids (4 B). Scattered writes are counted as bytes,
//   not as the partly filled sectors a GPU writes;
// - per level of c nodes, s of them splitting (half the next level's nodes): level_count
//   reads the nodes (16 B) and writes G counts, level_offsets reads and writes them,
//   level_write reads the nodes again and, per split, both ends' pairs and the search's probes
//   (8 B each) and writes two children and the child index (36 B);
// - summarize_level: per node its node read and its summary and size written (16 + 36 B), per
//   split node its children's summaries and sizes read (72 B); per triangle, once for the whole
//   build, its id and box read by the leaf that holds it (36 B), at the full bandwidth (which
//   level holds a leaf is not counted; most are in the wide levels near the bottom);
// - place_level: per node its node, its parent's node, placement and summary and the left
//   sibling's size read, its placement written (84 B);
// - emit_nodes: per hierarchy node its placement read (8 B), per BVH node its node and summary
//   read and the BvhNode written (80 B).
// Not modelled: caches (H100's L2 would hold the small levels' data), the two buffer fills
// before the build, overlap between launches.

#include <span>
#include <string>
#include <vector>

#include "renderer/bench/gpu_time_model.h"

namespace reel {

// One stage of the prediction: where its time goes.
struct LbvhStagePrediction {
    std::string name;  // bounds (and Morton codes), sort, hierarchy, summarize, place (and emit)
    int launches = 0;
    double bytes = 0;
    double memory_ms = 0, launch_ms = 0, planning_ms = 0;
    double total_ms() const { return memory_ms + launch_ms + planning_ms; }
};

struct LbvhBuildPrediction {
    GpuBuildPrediction total;  // builder "lbvh": the stages' sums and the host sync
    std::vector<LbvhStagePrediction> stages;
    int empty_levels = 0;  // queued past the tree's depth: launched, no nodes
};

// `level_nodes`: the hierarchy nodes of every level the build queued (last_level_nodes(), as
// many as lbvh_level_limit gives); `triangles` and `nodes` (BVH nodes emitted) of that build.
LbvhBuildPrediction predict_lbvh_build(const GpuSpec& gpu, std::span<const int> level_nodes,
                                       long long triangles, long long nodes);

// The levels and the stages' figures as one line: "51 levels queued, 21 past the tree's depth:
// bounds 0.068 ms (3 launches 0.012, memory 0.056, split search 0.000); sort ...".
std::string lbvh_stages_text(const LbvhBuildPrediction& p);

// The assumptions above, with `gpu`'s numbers, as Markdown bullets for the report.
std::string lbvh_model_assumptions(const GpuSpec& gpu);

}  // namespace reel
