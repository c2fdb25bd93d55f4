#pragma once
// Fingerprints of a tree, to compare builds across OpenCL implementations without moving the
// trees (`reel bvh --json`, tests/opencl_impls): one of every byte, and one of the topology
// alone (each node's child or leaf range, and the leaf order), which stays the same when a
// device's division rounds differently and only the boxes' last bits move.

#include <cstdint>
#include <string>

#include "bvh/bvh.h"

namespace reel {

struct TreeHashes {
    std::uint64_t bytes = 0;     // FNV-1a over the nodes and tri_indices as stored
    std::uint64_t topology = 0;  // FNV-1a over left_or_first, count and tri_indices
};

TreeHashes tree_hashes(const Bvh& bvh);

std::string to_hex(std::uint64_t value);  // 16 lower-case hex digits

}  // namespace reel
