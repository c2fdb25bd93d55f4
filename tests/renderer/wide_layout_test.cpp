// The trace-time 8-wide layout (renderer/trace/wide_layout.h) derived on the device: a tree over
// every triangle exactly once with boxes that hold their subtrees, byte-identical on repeat,
// for device- and host-built binary trees; and the traversal over it renders the same image
// whichever builder's tree it was derived from.

#include "renderer/trace/wide_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bvh/builder.h"
#include "kernels/shared/wide_node.h"
#include "sequences/sequence.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

test::DeviceScene build(const std::vector<Triangle>& tris, const std::string& builder,
                        const BuildSettings& settings = {}) {
    return test::build_on_device(tris, builder, settings);
}

template <typename T>
std::vector<T> download(const cl::Buffer& b, int count) {
    std::vector<T> out(static_cast<std::size_t>(count));
    if (count > 0)
        check_cl(test::shared_context().queue().enqueueReadBuffer(
                     b, CL_TRUE, 0, out.size() * sizeof(T), out.data()),
                 "clEnqueueReadBuffer(test data)");
    return out;
}

std::vector<Triangle> sphere_field(int n) {
    return open_sequence("builtin:sphere-field:n=" + std::to_string(n))->evaluate(0.0).triangles;
}

bool inside(const f32x4& v, const WideNode& n, int lane) {
    const float c[3] = {v.x, v.y, v.z};
    for (int axis = 0; axis < 3; ++axis)
        if (!(c[axis] >= n.bounds[2 * axis][lane] && c[axis] <= n.bounds[2 * axis + 1][lane]))
            return false;
    return true;
}

// Walks the layout from the root and checks every invariant traversal relies on. Returns
// the number of big leaves (more than REEL_WIDE_INLINE_COUNT triangles) it met.
int expect_valid_layout(const std::vector<Triangle>& tris, const std::string& builder,
                        const BuildSettings& settings = {}) {
    const test::DeviceScene b = build(tris, builder, settings);
    WideLayout layout(test::shared_context());
    const DeviceWideBvh& d = layout.convert(b.bvh);
    const int n = static_cast<int>(tris.size());
    EXPECT_GT(d.node_count, 0);
    // The capacity bound of wide_layout.cpp.
    const int inner = b.bvh.node_count / 2, leaves = b.bvh.node_count - inner;
    EXPECT_LE(d.node_count, inner / (REEL_WIDE - 1) + leaves / 2 + 2);
    const std::vector<WideNode> nodes = download<WideNode>(d.nodes, d.node_count);
    const std::vector<BvhNode> binary = download<BvhNode>(b.bvh.nodes, b.bvh.node_count);
    const std::vector<int> indices = download<int>(b.bvh.tri_indices, n);
    std::vector<int> node_seen(nodes.size(), 0), prim_seen(tris.size(), 0),
        pos_seen(tris.size(), 0);
    std::vector<int> stack = {0};
    int big_leaves = 0;
    if (!nodes.empty()) node_seen[0] = 1;
    while (!stack.empty()) {
        const WideNode& node = nodes[stack.back()];
        stack.pop_back();
        for (int k = 0; k < REEL_WIDE; ++k) {
            const int c = node.child[k];
            if (c == 0) {  // empty lane: a box that every slab test rejects
                EXPECT_EQ(node.count[k], 0);
                EXPECT_GT(node.bounds[0][k], node.bounds[1][k]);
                continue;
            }
            if (c > 0) {
                EXPECT_LT(c, d.node_count);
                if (c >= d.node_count) continue;
                EXPECT_EQ(node_seen[c]++, 0) << "node " << c << " reached twice";
                EXPECT_EQ(node.count[k], 0);
                const WideNode& child = nodes[c];
                for (int j = 0; j < REEL_WIDE; ++j) {
                    if (child.child[j] == 0) continue;
                    for (int axis = 0; axis < 3; ++axis) {
                        EXPECT_GE(child.bounds[2 * axis][j], node.bounds[2 * axis][k]);
                        EXPECT_LE(child.bounds[2 * axis + 1][j], node.bounds[2 * axis + 1][k]);
                    }
                }
                stack.push_back(c);
                continue;
            }
            const int payload = ~c;
            int first = payload >> 4, count = (payload & 15) + 1;
            if ((payload & 15) == REEL_WIDE_BIG_LEAF) {
                ++big_leaves;
                const BvhNode& leaf = binary.at(static_cast<std::size_t>(payload >> 4));
                EXPECT_GT(leaf.count, REEL_WIDE_INLINE_COUNT);
                first = leaf.left_or_first;
                count = leaf.count;
            }
            EXPECT_EQ(node.count[k], count);
            EXPECT_GT(count, 0);
            EXPECT_LE(first + count, n);
            if (count <= 0 || first + count > n) continue;
            for (int i = first; i < first + count; ++i) {
                EXPECT_EQ(pos_seen[i]++, 0) << "position " << i << " in two leaves";
                const int prim = indices[i];
                EXPECT_TRUE(prim >= 0 && prim < n) << prim;
                if (prim < 0 || prim >= n) continue;
                EXPECT_EQ(prim_seen[prim]++, 0) << "triangle " << prim << " twice";
                const Triangle& t = tris[prim];
                EXPECT_TRUE(inside(t.v0, node, k) && inside(t.v1, node, k) && inside(t.v2, node, k))
                    << "triangle " << prim << " outside its leaf box";
            }
        }
    }
    for (int i = 0; i < d.node_count; ++i) EXPECT_EQ(node_seen[i], 1) << "node " << i;
    for (int p = 0; p < n; ++p) EXPECT_EQ(prim_seen[p], 1) << "triangle " << p;
    // Wider than binary: a binary tree has node_count / 2 inner nodes, and a wide node
    // absorbs up to seven of them (fewer near the leaves); on average over two.
    if (n > 100) {
        EXPECT_LT(d.node_count, b.bvh.node_count / 4);
    }
    return big_leaves;
}

TEST(WideLayout, DeviceTreeCoversEveryTriangleOnce) {
    expect_valid_layout(sphere_field(20000), kDeviceBuilder);
}

TEST(WideLayout, HostBuiltTreesConvertAlike) {
    const std::vector<Triangle> tris = test::mirror_scene().scene.triangles;
    for (const char* builder : {"sweep", "binned-cpu"}) {
        SCOPED_TRACE(builder);
        expect_valid_layout(tris, builder);
    }
}

TEST(WideLayout, LeavesOfMoreThanFifteenTrianglesNameTheirBinaryNode) {
    BuildSettings settings;
    settings.leaf_size = 24;
    settings.max_leaf_size = 64;
    EXPECT_GT(expect_valid_layout(sphere_field(5000), kDeviceBuilder, settings), 0);
}

TEST(WideLayout, SmallScenesDownToALeafRoot) {
    const std::vector<Triangle> all = sphere_field(100);
    for (int n : {1, 2, 4, 5, 9, 17}) {
        SCOPED_TRACE(n);
        expect_valid_layout(std::vector<Triangle>(all.begin(), all.begin() + n), kDeviceBuilder);
    }
}

TEST(WideLayout, SameTreeGivesTheSameBytes) {
    const test::DeviceScene b = build(sphere_field(20000), kDeviceBuilder);
    WideLayout layout(test::shared_context());
    const int count = layout.convert(b.bvh).node_count;
    const std::vector<WideNode> a = download<WideNode>(layout.convert(b.bvh).nodes, count);
    EXPECT_GT(layout.last_levels(), 1);
    EXPECT_GT(layout.last_ms(), 0.0);
    ASSERT_EQ(layout.convert(b.bvh).node_count, count);
    const std::vector<WideNode> c = download<WideNode>(layout.convert(b.bvh).nodes, count);
    EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(WideNode)), 0);
}

TEST(WideLayout, EmptyBvhGivesAnEmptyLayout) {
    WideLayout layout(test::shared_context());
    EXPECT_EQ(layout.convert(DeviceBvh{}).node_count, 0);
    EXPECT_EQ(layout.last_ms(), 0.0);
}

// Closest hits depend on the tree only among triangles hit at exactly the same t (shared
// edges): the same frame rendered over every builder's tree, and over one with leaves of more
// than REEL_WIDE_INLINE_COUNT triangles (read through their binary node), must agree but for
// a pixel or two.
void expect_same_image(const Image& a, const Image& b, const TraceStats& as, const TraceStats& bs,
                       const std::string& name) {
    const test::ImageDiff d = test::compare_images(a, b, 1e-3);
    std::printf("[ %s ] %s\n", name.c_str(), test::describe(d).c_str());
    EXPECT_LT(d.mean_abs, 1e-5) << name;
    EXPECT_LE(d.pixels_over, 2) << name;
    EXPECT_EQ(as.primary_rays, bs.primary_rays) << name;
    EXPECT_NEAR(double(as.shadow_rays), double(bs.shadow_rays), 4) << name;
    EXPECT_NEAR(double(as.secondary_rays), double(bs.secondary_rays), 4) << name;
}

Image render_over(const test::TestScene& t, const test::DeviceScene& d, TraceStats* stats) {
    Tracer tracer(test::shared_context());
    const Image image = tracer.render(t.scene, d.triangles, d.bvh, t.camera, t.settings, stats);
    EXPECT_GT(stats->layout_ms, 0.0);
    return image;
}

TEST(WideTraversal, EveryBuildersTreeRendersTheSameImage) {
    for (const auto& [t, name] :
         {std::pair{test::shadows_scene(), "shadows"}, std::pair{test::mirror_scene(), "mirror"},
          std::pair{test::glass_scene(), "glass"}}) {
        TraceStats gs;
        const Image g = render_over(t, build(t.scene.triangles, kDeviceBuilder), &gs);
        for (const std::string& builder : builder_names()) {
            if (builder == kDeviceBuilder) continue;
            TraceStats bs;
            const Image b = render_over(t, build(t.scene.triangles, builder), &bs);
            expect_same_image(g, b, gs, bs, std::string(name) + " gpu vs " + builder);
        }
    }
}

TEST(WideTraversal, BigLeavesRenderLikeSmallOnes) {
    const test::TestScene t = test::shadows_scene();
    BuildSettings big;
    big.leaf_size = 24;
    big.max_leaf_size = 64;
    const test::DeviceScene d = build(t.scene.triangles, kDeviceBuilder, big);
    const std::vector<BvhNode> nodes = download<BvhNode>(d.bvh.nodes, d.bvh.node_count);
    EXPECT_TRUE(std::any_of(nodes.begin(), nodes.end(), [](const BvhNode& n) {
        return n.count > REEL_WIDE_INLINE_COUNT;
    })) << "no leaf is read through its binary node";
    TraceStats ss, bs;
    const Image small = render_over(t, build(t.scene.triangles, kDeviceBuilder), &ss);
    const Image b = render_over(t, d, &bs);
    expect_same_image(small, b, ss, bs, "leaves of 4 vs 24");
}

}  // namespace
}  // namespace reel
