// The trace-time 8-wide layout (renderer/wide_layout.h) derived on the device: a tree over
// every triangle exactly once with boxes that hold their subtrees, byte-identical on repeat,
// for device- and host-built binary trees; and the traversal over it renders what the
// binary traversal of the builder's tree renders.

#include "renderer/wide_layout.h"

#include <gtest/gtest.h>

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

// The wide traversal runs the same slab and triangle tests as the binary one, only in
// another order, so the images agree except where two triangles are hit at exactly the same
// t (shared edges) and the other one wins.
void expect_same_image_as_binary(const test::TestScene& t, const char* name) {
    Tracer wide(test::shared_context()), binary(test::shared_context());
    binary.set_traversal(Traversal::binary);
    TraceStats ws, bs;
    const Image a = test::render_device(t.scene, t.camera, t.settings, &ws, &wide);
    const Image b = test::render_device(t.scene, t.camera, t.settings, &bs, &binary);
    EXPECT_NE(binary.last_defines().find("REEL_TRAVERSAL_BINARY"), std::string::npos);
    EXPECT_EQ(wide.last_defines().find("REEL_TRAVERSAL_BINARY"), std::string::npos);
    EXPECT_GT(ws.layout_ms, 0.0);
    EXPECT_EQ(bs.layout_ms, 0.0);
    const test::ImageDiff d = test::compare_images(a, b, 1e-3);
    std::printf("[ %s ] wide vs binary traversal: %s\n", name, test::describe(d).c_str());
    EXPECT_LT(d.mean_abs, 1e-5) << name;
    EXPECT_LE(d.pixels_over, 2) << name;
    EXPECT_EQ(ws.primary_rays, bs.primary_rays);
    EXPECT_NEAR(double(ws.shadow_rays), double(bs.shadow_rays), 4);
    EXPECT_NEAR(double(ws.secondary_rays), double(bs.secondary_rays), 4);
}

TEST(WideTraversal, RendersWhatTheBinaryTraversalRenders) {
    expect_same_image_as_binary(test::shadows_scene(), "shadows");
    expect_same_image_as_binary(test::mirror_scene(), "mirror");
    expect_same_image_as_binary(test::glass_scene(), "glass");
}

// Big leaves go through the binary node (wide_node.h); closest hits and shadows must not care.
TEST(WideTraversal, BigLeavesRenderLikeTheBinaryTraversal) {
    const test::TestScene t = test::shadows_scene();
    BuildSettings settings;
    settings.leaf_size = 24;
    settings.max_leaf_size = 64;
    const test::DeviceScene b = build(t.scene.triangles, kDeviceBuilder, settings);
    Tracer wide(test::shared_context()), binary(test::shared_context());
    binary.set_traversal(Traversal::binary);
    const Image a = wide.render(t.scene, b.triangles, b.bvh, t.camera, t.settings, nullptr);
    const Image c = binary.render(t.scene, b.triangles, b.bvh, t.camera, t.settings, nullptr);
    const test::ImageDiff d = test::compare_images(a, c, 1e-3);
    EXPECT_LT(d.mean_abs, 1e-5) << test::describe(d);
    EXPECT_LE(d.pixels_over, 2) << test::describe(d);
}

}  // namespace
}  // namespace reel
