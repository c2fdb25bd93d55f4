// tree_hashes (bvh/tree_hash.h): the byte hash sees every bit, the topology hash only the links
// and the leaf order, so that trees of devices whose division rounds differently compare.

#include "bvh/tree_hash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace reel {
namespace {

Bvh two_leaves() {
    Bvh b;
    b.nodes.resize(3);
    b.nodes[0].left_or_first = 1;
    b.nodes[1] = {0, 0, 0, 0, 1, 1, 1, 1};
    b.nodes[2] = {1, 1, 1, 1, 2, 2, 2, 1};
    b.tri_indices = {1, 0};
    return b;
}

TEST(TreeHashes, BytesSeeBoxesTopologySeesLinksAndLeafOrder) {
    const Bvh a = two_leaves();
    const TreeHashes h = tree_hashes(a);
    EXPECT_EQ(tree_hashes(two_leaves()).bytes, h.bytes);

    Bvh box_moved = two_leaves();
    box_moved.nodes[2].max_x = std::nextafter(2.0f, 3.0f);
    EXPECT_NE(tree_hashes(box_moved).bytes, h.bytes);
    EXPECT_EQ(tree_hashes(box_moved).topology, h.topology);

    Bvh relinked = two_leaves();
    std::swap(relinked.nodes[1].left_or_first, relinked.nodes[2].left_or_first);
    EXPECT_NE(tree_hashes(relinked).topology, h.topology);

    Bvh reordered = two_leaves();
    reordered.tri_indices = {0, 1};
    EXPECT_NE(tree_hashes(reordered).topology, h.topology);
    EXPECT_EQ(to_hex(0x1234), "0000000000001234");
}

}  // namespace
}  // namespace reel
