/* Node stores shared by the build kernels. A node's box and its child/leaf fields are
 * written by different kernels (the box when the node's own bins are merged, by
 * bvh_node_set_box() of kernels/shared/bvh_node.h; the links when its level is emitted, here),
 * so each writes only its half. */
#ifndef REEL_KERNEL_NODE_WRITE_H
#define REEL_KERNEL_NODE_WRITE_H

#include "../shared/bvh_node.h"
#include "../shared/primitive.h"

REEL_INLINE void write_node_links(__global BvhNode* node, int left_or_first, int count) {
    node->left_or_first = left_or_first;
    node->count = count;
}

#endif
