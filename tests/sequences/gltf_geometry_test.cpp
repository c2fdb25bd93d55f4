#include "sequences/gltf_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sequences/gltf_animation.h"
#include "sequences/gltf_scene.h"
#include "tests/sequences/triangle_checks.h"
#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

glm::vec3 vec(const f32x4& v) { return {v.x, v.y, v.z}; }

std::vector<glm::vec3> vertices_of(const std::vector<Triangle>& tris) {
    std::vector<glm::vec3> out;
    for (const Triangle& t : tris) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) out.push_back(vec(v));
    }
    return out;
}

bool has_vertex(const std::vector<Triangle>& tris, const glm::vec3& p, float tolerance = 1e-5f) {
    for (const glm::vec3& v : vertices_of(tris)) {
        if (glm::all(glm::lessThanEqual(glm::abs(v - p), glm::vec3(tolerance)))) return true;
    }
    return false;
}

bool all_finite(const FrameScene& f) {
    for (const glm::vec3& v : vertices_of(f.triangles)) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
    }
    for (const glm::vec3& n : f.normals) {
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
    }
    return true;
}

// The largest distance between corresponding vertices of two soups of the same topology.
double max_distance(const std::vector<Triangle>& a, const std::vector<Triangle>& b) {
    const std::vector<glm::vec3> va = vertices_of(a), vb = vertices_of(b);
    EXPECT_EQ(va.size(), vb.size());
    double d = 0.0;
    for (std::size_t i = 0; i < std::min(va.size(), vb.size()); ++i) {
        d = std::max(d, double(glm::length(va[i] - vb[i])));
    }
    return d;
}

// Each mesh instance's primitives placed rigidly by one matrix, place(instance, globals), at
// the rest pose.
using Placement = std::function<glm::dmat4(const GltfGeometry&, const GltfMeshInstance&,
                                           const std::vector<glm::dmat4>&)>;
std::vector<Triangle> placed(const GltfDocument& doc, const Placement& place) {
    const GltfGeometry g = GltfGeometry::prepare(doc);
    const std::vector<glm::dmat4> globals =
        g.tree().global_transforms(gltf_rest_pose(doc).local_transforms);
    std::vector<Triangle> out;
    for (const GltfMeshInstance& inst : g.instances()) {
        const glm::dmat4 m = place(g, inst, globals);
        for (std::size_t p = 0; p < inst.primitive_count; ++p) {
            const GltfPrimitiveData& prim = g.primitives()[inst.first_primitive + p];
            for (std::size_t i = 0; i < prim.indices.size(); i += 3) {
                f32x4 v[3];
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec4 w =
                        m * glm::dvec4(glm::dvec3(prim.positions[prim.indices[i + k]]), 1.0);
                    v[k] = {float(w.x), float(w.y), float(w.z), 0.0f};
                }
                out.push_back({v[0], v[1], v[2]});
            }
        }
    }
    return out;
}

// Placed by the instancing node's global transform, as if there were no skins.
std::vector<Triangle> rigid_rest(const GltfDocument& doc) {
    return placed(doc, [](const GltfGeometry&, const GltfMeshInstance& inst,
                          const std::vector<glm::dmat4>& globals) { return globals[inst.node]; });
}

// Placed by the first joint's matrix global(joint 0) * inverseBind(0): where a skin's rest
// pose is its bind pose, every joint matrix is this one and skinning is rigid.
std::vector<Triangle> first_joint_rest(const GltfDocument& doc) {
    return placed(doc, [](const GltfGeometry& g, const GltfMeshInstance& inst,
                          const std::vector<glm::dmat4>& globals) {
        return gltf_joint_matrices(g.skins().at(inst.skin), globals)[0];
    });
}

TEST(GltfSkinning, SimpleSkinBendsAtTheSecondJoint) {
    // Joint 0 (node 1) stays at the origin, joint 1 (node 2) sits at y = 1 with inverse bind
    // translate(0, -1, 0) and rotates about z; at 1 s its rotation is keyframe 2, 90 degrees.
    const GltfScene scene = GltfScene::open(test::data_path("gltf/SimpleSkin/SimpleSkin.gltf"));
    const std::vector<Triangle> bind = scene.evaluate(0.0).triangles;
    ASSERT_EQ(bind.size(), 8u);
    EXPECT_LT(max_distance(bind, rigid_rest(scene.document())), 1e-6);  // t = 0: bind pose
    const FrameScene bent = scene.evaluate(1.0);
    ASSERT_EQ(bent.triangles.size(), 8u);
    // p' = sum_j w_j * global(j) * inverseBind(j) * p, with global(1) * IBM(1): p -> T(0,1,0)
    // Rz(90) T(0,-1,0) p, i.e. (x, y) -> (1 - y, x) + ... written out per vertex:
    EXPECT_TRUE(has_vertex(bent.triangles, {-0.5f, 0.0f, 0.0f}));    // weights (1, 0)
    EXPECT_TRUE(has_vertex(bent.triangles, {-0.25f, 0.5f, 0.0f}));   // (-.5, .5), (.75, .25)
    EXPECT_TRUE(has_vertex(bent.triangles, {-0.25f, 0.75f, 0.0f}));  // (-.5, 1), (.5, .5)
    EXPECT_TRUE(has_vertex(bent.triangles, {-1.0f, 0.5f, 0.0f}));    // (-.5, 2), (0, 1)
    EXPECT_TRUE(has_vertex(bent.triangles, {-1.0f, 1.5f, 0.0f}));    // (.5, 2), (0, 1)
    EXPECT_FALSE(has_vertex(bent.triangles, {0.5f, 2.0f, 0.0f}));
}

// A skinned asset animates without NaN, with a constant triangle count, and its bounds move.
// `bind_is_mesh_node`: the joints' bind matrices also equal the mesh node's global transform
// (not so for RiggedSimple, whose inverse bind matrices leave out its "Armature" node).
void expect_skinned_animation(const std::string& relative, std::size_t triangles,
                              double bind_tolerance, bool bind_is_mesh_node) {
    const GltfScene scene = GltfScene::open(test::data_path(relative));
    ASSERT_NE(scene.animation(), nullptr);
    GltfSceneOptions rest;
    rest.animate = false;
    const GltfScene still = GltfScene::open(test::data_path(relative), rest);
    // The rest pose of the joints is the bind pose: skinning reproduces the modelled mesh.
    const std::vector<Triangle> rest_tris = still.evaluate(0.0).triangles;
    const double size = test::bounds_of(rest_tris).max_extent();
    EXPECT_LT(max_distance(rest_tris, first_joint_rest(scene.document())), bind_tolerance * size);
    if (bind_is_mesh_node) {
        EXPECT_LT(max_distance(rest_tris, rigid_rest(scene.document())), bind_tolerance * size);
    }
    std::vector<test::Bounds> bounds;
    for (int i = 0; i <= 4; ++i) {
        const FrameScene f = scene.evaluate(scene.duration_s() * i / 4.0);
        EXPECT_EQ(f.triangles.size(), triangles);
        EXPECT_TRUE(all_finite(f));
        EXPECT_EQ(f.normals.size(), 3 * triangles);
        bounds.push_back(test::bounds_of(f.triangles));
        EXPECT_LT(bounds.back().max_extent(), 3.0 * size);  // no vertex flies off
    }
    double change = 0.0;
    for (const test::Bounds& b : bounds) {
        for (int a = 0; a < 3; ++a) {
            change = std::max(
                {change, std::abs(b.lo[a] - bounds[0].lo[a]), std::abs(b.hi[a] - bounds[0].hi[a])});
        }
    }
    EXPECT_GT(change, 0.01 * size);
}

TEST(GltfSkinning, RiggedSimpleBendsAndStaysFinite) {
    expect_skinned_animation("gltf/RiggedSimple/RiggedSimple.glb", 188, 1e-4, false);
}

TEST(GltfSkinning, CesiumManWalksAndStaysFinite) {
    expect_skinned_animation("gltf/CesiumMan/CesiumMan.glb", 4672, 1e-3, true);
}

TEST(GltfSkinning, JointIndexOutsideTheSkinIsAnError) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    const std::size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t joints =
        bin.add(std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0});
    const std::size_t weights = bin.add(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    const std::string path = test::write_gltf(
        dir, "joints", bin, test::buffer_views({{pos, 36}, {joints, 12}, {weights, 48}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"},
  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
"skins": [{"joints": [1, 2]}],
"nodes": [{"mesh": 0, "skin": 0}, {"children": [2]}, {"translation": [0, 5, 0]}],
"scenes": [{"nodes": [0, 1]}]
)");
    EXPECT_EQ(test::error_text([&] { GltfScene::open(path); }),
              path + ": mesh 0 primitive 0: joint index 3 out of range (skin 0 has 2 joints)");
}

TEST(GltfSkinning, MissingInverseBindMatricesAreIdentity) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    const std::size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t joints =
        bin.add(std::vector<std::uint16_t>{0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0});
    // Normalized unsigned bytes: 255 = 1, and (128, 127) sums to 1 after normalising.
    const std::size_t weights =
        bin.add(std::vector<std::uint8_t>{255, 0, 0, 0, 128, 127, 0, 0, 255, 0, 0, 0});
    const std::string path = test::write_gltf(
        dir, "no_ibm", bin, test::buffer_views({{pos, 36}, {joints, 24}, {weights, 12}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "VEC4"},
  {"bufferView": 2, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
"skins": [{"joints": [1, 2]}],
"nodes": [{"mesh": 0, "skin": 0, "translation": [100, 100, 100]},
          {"children": [2]}, {"translation": [0, 0, 4]}],
"scenes": [{"nodes": [0, 1]}]
)");
    // Joint 0 at the origin, joint 1 at z = 4; the mesh node's own translation is ignored.
    const std::vector<Triangle> tris = GltfScene::open(path).evaluate(0.0).triangles;
    ASSERT_EQ(tris.size(), 1u);
    EXPECT_NEAR(tris[0].v0.z, 0.0f, 1e-6f);
    EXPECT_NEAR(tris[0].v1.z, 4.0f * 127.0f / 255.0f, 1e-5f);
    EXPECT_NEAR(tris[0].v1.x, 1.0f, 1e-6f);
    EXPECT_NEAR(tris[0].v2.z, 4.0f, 1e-6f);
    EXPECT_NEAR(tris[0].v2.y, 1.0f, 1e-6f);
}

TEST(GltfMorph, SimpleMorphWeightsMoveTheApex) {
    // Base (0,0,0) (1,0,0) (.5,.5,0); target 0 moves vertex 2 by (-1,1,0), target 1 by (1,1,0).
    // Weight keyframes at 0..4 s: (0,0) (0,1) (1,1) (1,0) (0,0); the mesh's default is (.5,.5).
    const std::string path = test::data_path("gltf/SimpleMorph/SimpleMorph.gltf");
    const GltfScene scene = GltfScene::open(path);
    auto apex = [&](double t) { return vec(scene.evaluate(t).triangles.at(0).v2); };
    EXPECT_EQ(apex(0.0), glm::vec3(0.5f, 0.5f, 0.0f));  // weights 0: the base shape
    EXPECT_EQ(apex(1.0), glm::vec3(1.5f, 1.5f, 0.0f));
    EXPECT_EQ(apex(1.5), glm::vec3(1.0f, 2.0f, 0.0f));  // weights (.5, 1)
    EXPECT_EQ(apex(2.0), glm::vec3(0.5f, 2.5f, 0.0f));
    EXPECT_EQ(apex(9.0), glm::vec3(0.5f, 0.5f, 0.0f));  // clamped to (0, 0)
    EXPECT_EQ(vec(scene.evaluate(1.0).triangles[0].v1), glm::vec3(1.0f, 0.0f, 0.0f));
    GltfSceneOptions rest;
    rest.animate = false;
    EXPECT_EQ(vec(GltfScene::open(path, rest).evaluate(1.0).triangles[0].v2),
              glm::vec3(0.5f, 1.5f, 0.0f));
}

TEST(GltfMorph, AnimatedMorphCubeStartsAtTheBaseShapeAndMorphsPositionsAndNormals) {
    const GltfScene scene =
        GltfScene::open(test::data_path("gltf/AnimatedMorphCube/AnimatedMorphCube.glb"));
    const GltfDocument& doc = scene.document();
    EXPECT_EQ(scene.pose_at(0.0).morph_weights[0], (std::vector<double>{0.0, 0.0}));
    EXPECT_LT(max_distance(scene.evaluate(0.0).triangles, rigid_rest(doc)), 1e-6);

    // At 2 s both weights are non-zero: each vertex is base + w0 d0 + w1 d1, then placed.
    const double t = 2.0;
    const std::vector<double> w = scene.pose_at(t).morph_weights[0];
    ASSERT_EQ(w.size(), 2u);
    EXPECT_GT(w[0] + w[1], 0.1);
    const GltfPrimitiveData& prim = scene.geometry().primitives()[0];
    const glm::dmat4 node =
        scene.geometry().tree().global_transforms(scene.pose_at(t).local_transforms)[0];
    const FrameScene f = scene.evaluate(t);
    ASSERT_EQ(f.triangles.size(), prim.triangle_count());
    double moved = 0.0;
    for (std::size_t i = 0; i < prim.indices.size(); ++i) {
        const std::uint32_t v = prim.indices[i];
        const glm::dvec3 p = glm::dvec3(prim.positions[v]) +
                             w[0] * glm::dvec3(prim.position_deltas[0][v]) +
                             w[1] * glm::dvec3(prim.position_deltas[1][v]);
        const glm::vec3 expected(node * glm::dvec4(p, 1.0));
        const f32x4& got = (&f.triangles[i / 3].v0)[i % 3];  // the node does not mirror
        EXPECT_NEAR(glm::length(vec(got) - expected), 0.0f, 1e-5f) << i;
        moved = std::max(moved, glm::length(w[0] * glm::dvec3(prim.position_deltas[0][v]) +
                                            w[1] * glm::dvec3(prim.position_deltas[1][v])));
        glm::dvec3 n = glm::dvec3(prim.normals[v]) + w[0] * glm::dvec3(prim.normal_deltas[0][v]) +
                       w[1] * glm::dvec3(prim.normal_deltas[1][v]);
        n = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(node))) * n);
        EXPECT_NEAR(glm::length(f.normals[i] - glm::vec3(n)), 0.0f, 1e-5f) << i;
    }
    EXPECT_GT(moved, 0.001);
}

TEST(GltfNormals, InverseTransposeMirroringAndFlatFallback) {
    test::ScratchDir dir;
    const std::string path = test::write_mirroring_gltf(dir);
    const GltfScene scene = GltfScene::open(path);
    const FrameScene f = scene.evaluate(0.0);
    ASSERT_EQ(f.triangles.size(), 2u);
    ASSERT_EQ(f.normals.size(), 6u);
    ASSERT_EQ(f.uvs.size(), 6u);
    // Mirrored by x -> -2x: winding (a, c, b), and normals and UVs follow the same order.
    EXPECT_EQ(vec(f.triangles[0].v1), glm::vec3(0, 1, 0));
    EXPECT_EQ(vec(f.triangles[0].v2), glm::vec3(-2, 0, 0));
    // Inverse transpose of diag(-2, 1, 1) is diag(-1/2, 1, 1): (1, 1, 0) -> (-1/2, 1, 0).
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 1.0f, 0.0f));
    EXPECT_NEAR(glm::length(f.normals[0] - expected), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(f.normals[1] - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);  // vertex c
    EXPECT_NEAR(glm::length(f.normals[2] - expected), 0.0f, 1e-6f);
    EXPECT_EQ(f.uvs[1], glm::vec2(0, 1));
    EXPECT_EQ(f.uvs[2], glm::vec2(1, 0));
    // The primitive without NORMAL gets its face normal, without TEXCOORD_0 zeros, without a
    // material the default material after the file's one.
    for (int k = 3; k < 6; ++k) {
        EXPECT_EQ(f.normals[k], glm::vec3(0, 0, 1));
        EXPECT_EQ(f.uvs[k], glm::vec2(0, 0));
    }
    EXPECT_EQ(f.material_ids, (std::vector<std::uint32_t>{0, 1}));
    ASSERT_EQ(f.materials.size(), 2u);
    EXPECT_EQ(f.materials[0].name, "only");
}

TEST(GltfNormals, BoxNormalsAreUnitAndMatchTheFaces) {
    const FrameScene f = GltfScene::open(test::data_path("gltf/Box/Box.glb")).evaluate(0.0);
    ASSERT_EQ(f.normals.size(), 3 * f.triangles.size());
    EXPECT_TRUE(f.uvs.empty());  // Box has no TEXCOORD_0
    for (std::size_t i = 0; i < f.triangles.size(); ++i) {
        const Triangle& t = f.triangles[i];
        const glm::vec3 face =
            glm::normalize(glm::cross(vec(t.v1) - vec(t.v0), vec(t.v2) - vec(t.v0)));
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(glm::length(f.normals[3 * i + k]), 1.0f, 1e-6f);
            EXPECT_NEAR(glm::dot(f.normals[3 * i + k], face), 1.0f, 1e-5f) << i;
        }
    }
}

TEST(GltfGeometry, DuckHasUvsAndMilkTruckInstancesShareMeshes) {
    const FrameScene duck = GltfScene::open(test::data_path("gltf/Duck/Duck.glb")).evaluate(0.0);
    EXPECT_EQ(duck.triangles.size(), 4212u);
    ASSERT_EQ(duck.uvs.size(), 3 * duck.triangles.size());
    ASSERT_EQ(duck.material_ids.size(), duck.triangles.size());
    for (std::uint32_t id : duck.material_ids) EXPECT_EQ(id, 0u);
    for (const glm::vec2& uv : duck.uvs) {
        EXPECT_TRUE(uv.x >= -0.01f && uv.x <= 1.01f && uv.y >= -0.01f && uv.y <= 1.01f);
    }
    const GltfGeometry truck = GltfGeometry::prepare(
        GltfDocument::load(test::data_path("gltf/CesiumMilkTruck/CesiumMilkTruck.glb")));
    EXPECT_EQ(truck.triangle_count(), 3624u);  // 2856 unique: the wheel mesh is used twice
    std::size_t unique = 0;
    for (const GltfPrimitiveData& p : truck.primitives()) unique += p.triangle_count();
    EXPECT_EQ(unique, 2856u);
}

TEST(GltfNodeTree, BrokenHierarchiesAreErrors) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    bin.add(std::vector<float>{0, 0, 0});
    auto write = [&](const std::string& name, const std::string& nodes) {
        return test::write_gltf(dir, name, bin,
                                "\"nodes\": " + nodes + R"(, "scenes": [{"nodes": [0]}])");
    };
    const std::string cycle =
        write("cycle", R"([{"children": [1]}, {"children": [2]}, {"children": [1]}])");
    EXPECT_EQ(test::error_text([&] { GltfNodeTree::build(GltfDocument::load(cycle)); }),
              cycle + ": node 1 is a child of both node 0 and node 2");
    const std::string loop = write("loop", R"([{}, {"children": [2]}, {"children": [1]}])");
    EXPECT_EQ(test::error_text([&] { GltfNodeTree::build(GltfDocument::load(loop)); }),
              loop + ": node 1 is part of a cycle");
    const std::string missing = write("missing", R"([{"children": [7]}])");
    EXPECT_EQ(test::error_text([&] { GltfNodeTree::build(GltfDocument::load(missing)); }),
              missing + ": node 0: child 7 does not exist (1 nodes)");
}

}  // namespace
}  // namespace reel
