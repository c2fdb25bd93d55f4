#include "bvh/tree_hash.h"

#include <cstdio>
#include <cstring>

namespace reel {
namespace {

// FNV-1a, 64 bits: short, dependency-free and enough to tell trees apart in a test.
struct Fnv1a {
    std::uint64_t state = 0xcbf29ce484222325ull;
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) state = (state ^ p[i]) * 0x100000001b3ull;
    }
};

}  // namespace

TreeHashes tree_hashes(const Bvh& bvh) {
    Fnv1a bytes, topology;
    bytes.add(bvh.nodes.data(), bvh.nodes.size() * sizeof(BvhNode));
    for (const BvhNode& n : bvh.nodes) {
        topology.add(&n.left_or_first, sizeof n.left_or_first);
        topology.add(&n.count, sizeof n.count);
    }
    const std::size_t index_bytes = bvh.tri_indices.size() * sizeof(std::uint32_t);
    bytes.add(bvh.tri_indices.data(), index_bytes);
    topology.add(bvh.tri_indices.data(), index_bytes);
    return {bytes.state, topology.state};
}

std::string to_hex(std::uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

}  // namespace reel
