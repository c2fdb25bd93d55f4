/* Node stores shared by the build kernels. A node's box and its child/leaf fields are
 * written by different kernels (the box when the node's own bins are merged, the links when
 * its level is emitted), so each writes only its half. */
#ifndef REEL_KERNEL_NODE_WRITE_H
#define REEL_KERNEL_NODE_WRITE_H

#include "../shared/bvh_node.h"
#include "../shared/primitive.h"

REEL_INLINE void write_node_box(__global BvhNode* node, Aabb box) {
    node->min_x = box.lo.x;
    node->min_y = box.lo.y;
    node->min_z = box.lo.z;
    node->max_x = box.hi.x;
    node->max_y = box.hi.y;
    node->max_z = box.hi.z;
}

REEL_INLINE void write_node_links(__global BvhNode* node, int left_or_first, int count) {
    node->left_or_first = left_or_first;
    node->count = count;
}

#endif
