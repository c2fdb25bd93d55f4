#include "sequences/gltf_mesh.h"

#include <gtest/gtest.h>

#include <array>

#include "kernels/host/error.h"
#include "tests/sequences/triangle_checks.h"
#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

using Vec = std::array<float, 3>;

// The message load_gltf_triangles() rejects `path` with.
std::string error_of(const std::string& path) {
    return test::error_text([&] { load_gltf_triangles(path); });
}

void expect_vertex(const f32x4& v, const Vec& p, float tolerance = 0.0f) {
    EXPECT_NEAR(v.x, p[0], tolerance);
    EXPECT_NEAR(v.y, p[1], tolerance);
    EXPECT_NEAR(v.z, p[2], tolerance);
    EXPECT_EQ(v.w, 0.0f);
}

void expect_triangle(const Triangle& t, const Vec& a, const Vec& b, const Vec& c,
                     float tolerance = 0.0f) {
    expect_vertex(t.v0, a, tolerance);
    expect_vertex(t.v1, b, tolerance);
    expect_vertex(t.v2, c, tolerance);
}

struct AssetCount {
    const char* path;
    std::size_t triangles;  // "as instanced in scene" in shared/data/README.md
};

class GltfAsset : public ::testing::TestWithParam<AssetCount> {};

TEST_P(GltfAsset, TriangleCountMatchesTheDataReadme) {
    std::vector<std::string> warnings;
    const std::vector<Triangle> tris =
        load_gltf_triangles(test::data_path(GetParam().path), &warnings);
    EXPECT_EQ(tris.size(), GetParam().triangles);
    const test::Bounds b = test::bounds_of(tris);
    for (int axis = 0; axis < 3; ++axis) EXPECT_TRUE(std::isfinite(b.extent(axis)));
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, GltfAsset,
    ::testing::Values(AssetCount{"gltf/AnimatedCube/AnimatedCube.gltf", 12},
                      AssetCount{"gltf/AnimatedMorphCube/AnimatedMorphCube.glb", 12},
                      AssetCount{"gltf/AnimatedTriangle/AnimatedTriangle.gltf", 1},
                      AssetCount{"gltf/AttenuationTest/AttenuationTest.glb", 292},
                      AssetCount{"gltf/Box/Box.glb", 12},
                      AssetCount{"gltf/BoxAnimated/BoxAnimated.glb", 254},
                      AssetCount{"gltf/Cameras/Cameras.gltf", 2},
                      AssetCount{"gltf/CesiumMan/CesiumMan.glb", 4672},
                      AssetCount{"gltf/CesiumMilkTruck/CesiumMilkTruck.glb", 3624},
                      AssetCount{"gltf/Duck/Duck.glb", 4212},
                      AssetCount{"gltf/InterpolationTest/InterpolationTest.glb", 110},
                      AssetCount{"gltf/LightsPunctualLamp/LightsPunctualLamp.gltf", 6000},
                      AssetCount{"gltf/MorphPrimitivesTest/MorphPrimitivesTest.glb", 32},
                      AssetCount{"gltf/RiggedFigure/RiggedFigure.glb", 256},
                      AssetCount{"gltf/RiggedSimple/RiggedSimple.glb", 188},
                      AssetCount{"gltf/SimpleMorph/SimpleMorph.gltf", 1},
                      AssetCount{"gltf/SimpleSkin/SimpleSkin.gltf", 8},
                      AssetCount{"gltf/SimpleSparseAccessor/SimpleSparseAccessor.gltf", 12},
                      AssetCount{"gltf/Suzanne/Suzanne.gltf", 3936},
                      AssetCount{"gltf/TransmissionRoughnessTest/TransmissionRoughnessTest.glb",
                                 77792},
                      AssetCount{"gltf/TransmissionTest/TransmissionTest.glb", 128775},
                      AssetCount{"gltf/Triangle/Triangle.gltf", 1}),
    [](const auto& info) {
        std::string s = info.param.path;
        s = s.substr(s.rfind('/') + 1);
        for (char& c : s) {
            if (c == '.') c = '_';
        }
        return s;
    });

TEST(GltfMesh, BoxNodeMatrixIsApplied) {
    // Box.glb: node 0 has matrix rotating -90 degrees about x, (x, y, z) -> (x, z, -y), over
    // node 1 with the mesh. The first triangle is stored as (-.5,-.5,.5) (.5,-.5,.5) (-.5,.5,.5).
    const GltfDocument doc = GltfDocument::load(test::data_path("gltf/Box/Box.glb"));
    const GltfPose rest = gltf_rest_pose(doc);
    const std::vector<Triangle> world = gltf_triangles(doc, rest);
    ASSERT_EQ(world.size(), 12u);
    expect_triangle(world[0], {-0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, -0.5f});

    GltfPose identity = rest;
    for (glm::dmat4& m : identity.local_transforms) m = glm::dmat4(1.0);
    const std::vector<Triangle> local = gltf_triangles(doc, identity);
    ASSERT_EQ(local.size(), world.size());
    expect_triangle(local[0], {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f});
    for (std::size_t i = 0; i < local.size(); ++i) {
        const f32x4* l = &local[i].v0;
        const f32x4* w = &world[i].v0;
        for (int k = 0; k < 3; ++k) expect_vertex(w[k], {l[k].x, l[k].z, -l[k].y}, 1e-6f);
    }
}

TEST(GltfMesh, ConvertsStripsAndFansAndSkipsPointsAndLines) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    std::vector<float> interleaved;  // x, y, z, unused: byteStride 16
    for (int i = 0; i < 5; ++i) {
        interleaved.insert(interleaved.end(), {float(i), 2.0f * i + 1, 3.0f * i + 2, 99.0f});
    }
    const std::size_t positions = bin.add(interleaved);
    const std::size_t strip = bin.add(std::vector<std::uint8_t>{0, 1, 2, 3, 4});
    const std::size_t fan = bin.add(std::vector<std::uint16_t>{0, 1, 2, 3, 4});
    const std::size_t loose = bin.add(std::vector<float>{7, 7, 7, 8, 8, 8, 9, 9, 9});
    const std::size_t list = bin.add(std::vector<std::uint32_t>{4, 3, 2});
    const std::string path = test::write_gltf(
        dir, "modes", bin,
        test::buffer_views({{positions, 80, 16}, {strip, 5}, {fan, 10}, {loose, 36}, {list, 12}}) +
            R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 5, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5121, "count": 5, "type": "SCALAR"},
  {"bufferView": 2, "componentType": 5123, "count": 5, "type": "SCALAR"},
  {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 4, "componentType": 5125, "count": 3, "type": "SCALAR"}],
"meshes": [{"primitives": [
  {"attributes": {"POSITION": 0}, "indices": 1, "mode": 5},
  {"attributes": {"POSITION": 0}, "indices": 2, "mode": 6},
  {"attributes": {"POSITION": 3}},
  {"attributes": {"POSITION": 0}, "indices": 4, "mode": 4},
  {"attributes": {"POSITION": 0}, "mode": 0},
  {"attributes": {"POSITION": 0}, "indices": 1, "mode": 1},
  {"attributes": {"POSITION": 0}, "indices": 1, "mode": 3}]}],
"nodes": [{"mesh": 0}],
"scenes": [{"nodes": [0]}]
)");
    const std::vector<Triangle> tris = load_gltf_triangles(path);
    ASSERT_EQ(tris.size(), 8u);
    auto p = [](int i) { return Vec{float(i), 2.0f * i + 1, 3.0f * i + 2}; };
    // Strip: (0 1 2) (1 3 2) (2 3 4).
    expect_triangle(tris[0], p(0), p(1), p(2));
    expect_triangle(tris[1], p(1), p(3), p(2));
    expect_triangle(tris[2], p(2), p(3), p(4));
    // Fan: (1 2 0) (2 3 0) (3 4 0).
    expect_triangle(tris[3], p(1), p(2), p(0));
    expect_triangle(tris[4], p(2), p(3), p(0));
    expect_triangle(tris[5], p(3), p(4), p(0));
    // Non-indexed triangles, then 32-bit indices.
    expect_triangle(tris[6], {7, 7, 7}, {8, 8, 8}, {9, 9, 9});
    expect_triangle(tris[7], p(4), p(3), p(2));
}

TEST(GltfMesh, TriangleListIndicesFollowsTheSpec) {
    const std::vector<std::uint32_t> six = {10, 11, 12, 13, 14, 15};
    EXPECT_EQ(triangle_list_indices(5, six),
              (std::vector<std::uint32_t>{10, 11, 12, 11, 13, 12, 12, 13, 14, 13, 15, 14}));
    EXPECT_EQ(triangle_list_indices(6, {10, 11, 12, 13}),
              (std::vector<std::uint32_t>{11, 12, 10, 12, 13, 10}));
    EXPECT_EQ(triangle_list_indices(4, six), six);
    EXPECT_TRUE(triangle_list_indices(5, {1, 2}).empty());
    EXPECT_TRUE(triangle_list_indices(0, six).empty());
    EXPECT_THROW(triangle_list_indices(4, {1, 2, 3, 4}), Error);
}

TEST(GltfMesh, WalksTrsAndMatrixHierarchyOfTheDefaultScene) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    const std::size_t tri = bin.add(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1});
    const std::size_t other = bin.add(std::vector<float>{50, 50, 50, 51, 50, 50, 50, 51, 50});
    const std::string path =
        test::write_gltf(dir, "trs", bin, test::buffer_views({{tri, 36}, {other, 36}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]},
           {"primitives": [{"attributes": {"POSITION": 1}}]}],
"nodes": [
  {"children": [1], "translation": [10, 0, 0],
   "rotation": [0, 0, 0.7071067811865476, 0.7071067811865476], "scale": [2, 2, 2]},
  {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]},
  {"mesh": 1},
  {"mesh": 0, "scale": [-1, 1, 1]}],
"scenes": [{"nodes": [2]}, {"nodes": [0, 3]}],
"scene": 1
)");
    const std::vector<Triangle> tris = load_gltf_triangles(path);
    ASSERT_EQ(tris.size(), 2u);  // scene 1 only: mesh 1 (node 2) is not shown
    // T(10,0,0) * Rz(90) * S(2) * T(0,0,5): (x, y, z) -> (10 - 2y, 2x, 2z + 10).
    expect_triangle(tris[0], {10, 2, 10}, {8, 0, 10}, {10, 0, 12}, 1e-5f);
    // A mirroring transform reverses the winding: (a, c, b).
    expect_triangle(tris[1], {-1, 0, 0}, {0, 0, 1}, {0, 1, 0});
}

TEST(GltfMesh, MorphTargetsUseMeshOrNodeWeights) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    const std::size_t base = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t delta = bin.add(std::vector<float>{0, 0, 2, 0, 0, 2, 0, 0, 2});
    const std::string path =
        test::write_gltf(dir, "morph", bin, test::buffer_views({{base, 36}, {delta, 36}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}]}],
            "weights": [0.25]}],
"nodes": [{"mesh": 0}, {"mesh": 0, "weights": [1.0]}],
"scenes": [{"nodes": [0, 1]}]
)");
    const std::vector<Triangle> tris = load_gltf_triangles(path);
    ASSERT_EQ(tris.size(), 2u);
    expect_triangle(tris[0], {0, 0, 0.5f}, {1, 0, 0.5f}, {0, 1, 0.5f});
    expect_triangle(tris[1], {0, 0, 2}, {1, 0, 2}, {0, 1, 2});
}

TEST(GltfMesh, SparseAccessorValuesAreSubstituted) {
    // SimpleSparseAccessor: a 7 x 2 grid at y = 0 and 1; sparse values move vertices 8, 10 and
    // 12 to y = 2, 3 and 4.
    const std::vector<Triangle> tris =
        load_gltf_triangles(test::data_path("gltf/SimpleSparseAccessor/SimpleSparseAccessor.gltf"));
    const test::Bounds b = test::bounds_of(tris);
    EXPECT_EQ(b.hi[1], 4.0);
    EXPECT_EQ(b.lo[1], 0.0);
    EXPECT_EQ(b.extent(0), 6.0);
    bool found = false;
    for (const Triangle& t : tris) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) found |= v.x == 3.0f && v.y == 3.0f;
    }
    EXPECT_TRUE(found);
}

TEST(GltfMesh, ErrorsNameTheFile) {
    test::ScratchDir dir;
    const std::string garbage = dir.write("corrupt.glb", std::string(64, '\x17') + "not glTF");
    std::string e = error_of(garbage);
    EXPECT_EQ(e.rfind(garbage + ": cannot load glTF: ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;

    const std::string json =
        dir.write("bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
    e = error_of(json);
    EXPECT_EQ(e.rfind(json + ": cannot load glTF: ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;

    const std::string missing = test::data_path("gltf/Box/NoSuchBox.glb");
    EXPECT_EQ(error_of(missing), missing + ": no such file");

    test::BinaryBuffer bin;
    bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t idx = bin.add(std::vector<std::uint16_t>{0, 1, 7});
    const std::string index_range =
        test::write_gltf(dir, "index", bin, test::buffer_views({{0, 36}, {idx, 6}}) + R"(,
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
              {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
"nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
)");
    EXPECT_EQ(error_of(index_range),
              index_range + ": mesh 0 primitive 0: index 7 out of range (3 vertices)");

    const std::string overrun = test::write_gltf(dir, "overrun", bin, R"(
"bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
)");
    e = error_of(overrun);
    EXPECT_EQ(e, overrun + ": accessor 0: data needs bytes 0..48 of bufferView 0, which has 36");

    // tinygltf 2.7 leaves this check to the image callback (found by reel_gltf_fuzzer).
    const std::string image_overrun = test::write_gltf(dir, "image", bin, R"(
"bufferViews": [{"buffer": 0, "byteOffset": 8, "byteLength": 4096}],
"images": [{"bufferView": 0, "mimeType": "image/png"}],
"nodes": [{}], "scenes": [{"nodes": [0]}]
)");
    EXPECT_EQ(error_of(image_overrun),
              image_overrun +
                  ": cannot load glTF: image 0: bufferView 0 lies outside its buffer (44 bytes)");

    const std::string empty =
        test::write_gltf(dir, "empty", bin, R"("nodes": [{}], "scenes": [{"nodes": [0]}])");
    EXPECT_EQ(error_of(empty), empty + ": no triangles in scene 0");

    // A buffer URI that names a folder: tinygltf 2.7 sized its read by seeking to the end,
    // which a folder answers with LLONG_MAX (std::bad_alloc; found by reel_gltf_fuzzer). A %00
    // in the URI shows as \0 instead of cutting the message off.
    std::filesystem::create_directory(dir.path() / "folder");
    for (const std::string& uri : {std::string("folder"), std::string("folder%00x")}) {
        const std::string folder_uri =
            dir.write("folder_uri.gltf",
                      R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri +
                          R"(", "byteLength": 4}], "nodes": [{}], "scenes": [{"nodes": [0]}]})");
        e = error_of(folder_uri);
        EXPECT_EQ(e.rfind(folder_uri + ": cannot load glTF: ", 0), 0u) << e;
        const std::string shown = uri == "folder" ? uri : std::string("folder\\0x");
        EXPECT_NE(e.find("/" + shown + " : not a regular file"), std::string::npos) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

// Sizes and offsets from the file that overflow 32-bit (or, multiplied, 64-bit) arithmetic
// must end in an error naming the file and the accessor, not in a crash, a huge allocation or
// a read past the buffer (issue 26).
TEST(GltfMesh, HugeCountsOffsetsAndStridesAreErrors) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});  // 36 bytes
    const std::string draw =
        R"("meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
)";

    // count near 2^31 over a 36-byte view: 12 * (2^31 - 2) + 12 bytes.
    const std::string count =
        test::write_gltf(dir, "count", bin, test::buffer_views({{0, 36}}) + R"(,
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 2147483647, "type": "VEC3"}],
)" + draw);
    EXPECT_EQ(
        error_of(count),
        count + ": accessor 0: data needs bytes 0..25769803764 of bufferView 0, which has 36");

    // The same count with no bufferView stands for zeros the file does not hold.
    const std::string zeros = test::write_gltf(dir, "zeros", bin, R"(
"accessors": [{"componentType": 5126, "count": 2147483647, "type": "VEC3"}],
)" + draw);
    EXPECT_EQ(error_of(zeros),
              zeros +
                  ": accessor 0: count 2147483647 is too large for an accessor without a "
                  "bufferView (at most 89478485 elements of this type)");

    // A bufferView offset near 2^32 (byteOffset + byteLength wraps in 32 bits).
    const std::string offset = test::write_gltf(dir, "offset", bin, R"(
"bufferViews": [{"buffer": 0, "byteOffset": 4294967290, "byteLength": 36}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
)" + draw);
    EXPECT_EQ(error_of(offset),
              offset + ": accessor 0: bufferView 0 lies outside its buffer (36 bytes)");

    // byteStride 16 for three VEC3 floats: the last one ends at byte 44 of a 36-byte view.
    const std::string stride =
        test::write_gltf(dir, "stride", bin, test::buffer_views({{0, 36, 16}}) + R"(,
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
)" + draw);
    EXPECT_EQ(error_of(stride),
              stride + ": accessor 0: data needs bytes 0..44 of bufferView 0, which has 36");

    for (const std::string& path : {count, zeros, offset, stride})
        EXPECT_EQ(error_of(path).find('\n'), std::string::npos) << path;
}

TEST(GltfMesh, AMorphTargetShorterThanItsPositionsIsAnError) {
    test::ScratchDir dir;
    test::BinaryBuffer bin;
    const std::size_t base = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t delta = bin.add(std::vector<float>{0, 0, 2, 0, 0, 2});  // 2 of 3 vertices
    const std::string path = test::write_gltf(dir, "short_morph", bin,
                                              test::buffer_views({{base, 36}, {delta, 24}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}]}],
            "weights": [0.5]}],
"nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
)");
    EXPECT_EQ(error_of(path),
              path + ": mesh 0 primitive 0: morph target 0 POSITION has 2 elements, expected 3");
}

}  // namespace
}  // namespace reel
