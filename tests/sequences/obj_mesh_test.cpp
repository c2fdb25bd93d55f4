#include "sequences/obj_mesh.h"

#include <gtest/gtest.h>

#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

// The message load_obj_triangles() rejects `path` with.
std::string error_of(const std::string& path) {
    return test::error_text([&] { load_obj_triangles(path); });
}

void expect_vertex(const f32x4& v, float x, float y, float z) {
    EXPECT_EQ(v.x, x);
    EXPECT_EQ(v.y, y);
    EXPECT_EQ(v.z, z);
    EXPECT_EQ(v.w, 0.0f);
}

TEST(ObjMesh, AssetTriangleCountsMatchTheDataReadme) {
    EXPECT_EQ(load_obj_triangles(test::data_path("obj/bunny.obj")).size(), 3674u);
    EXPECT_EQ(load_obj_triangles(test::data_path("obj/teapot.obj")).size(), 992u);
    EXPECT_EQ(load_obj_triangles(test::data_path("obj/dragon_res3.obj")).size(), 47794u);
}

TEST(ObjMesh, BunnyFirstFaceUsesTheFileVertices) {
    // bunny.obj's first vertex (line 4) is "v 1.301895 0.122622 2.550061".
    const std::vector<Triangle> tris = load_obj_triangles(test::data_path("obj/bunny.obj"));
    bool found = false;
    for (const Triangle& t : tris) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            found |= v.x == 1.301895f && v.y == 0.122622f && v.z == 2.550061f;
        }
    }
    EXPECT_TRUE(found);
}

TEST(ObjMesh, TriangulatesPolygonsAndConcatenatesShapes) {
    test::ScratchDir dir;
    const std::string path = dir.write("shapes.obj",
                                       "# two groups: a quad and a triangle with a negative index\n"
                                       "o first\n"
                                       "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\n"
                                       "f 1 2 3 4\n"
                                       "o second\n"
                                       "v 5 5 5\n"
                                       "f 1/1 -1 2\n"
                                       "vt 0 0\n");
    std::vector<std::string> warnings;
    const std::vector<Triangle> tris = load_obj_triangles(path, &warnings);
    ASSERT_EQ(tris.size(), 3u);
    // The quad's two triangles cover exactly its four corners.
    for (const Triangle& t : {tris[0], tris[1]}) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            EXPECT_EQ(v.z, 0.0f);
            EXPECT_TRUE(v.x == 0.0f || v.x == 2.0f);
        }
    }
    expect_vertex(tris[2].v0, 0, 0, 0);
    expect_vertex(tris[2].v1, 5, 5, 5);
    expect_vertex(tris[2].v2, 2, 0, 0);
}

TEST(ObjMesh, WarningsAreReturnedNotPrinted) {
    test::ScratchDir dir;
    const std::string path =
        dir.write("mtl.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::vector<std::string> warnings;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    EXPECT_EQ(load_obj_triangles(path, &warnings).size(), 1u);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    ASSERT_FALSE(warnings.empty());
    EXPECT_EQ(warnings[0].rfind(path + ": ", 0), 0u) << warnings[0];
    EXPECT_NE(warnings[0].find("missing.mtl"), std::string::npos) << warnings[0];
    EXPECT_EQ(load_obj_triangles(path).size(), 1u);  // no out-parameter: ignored
}

TEST(ObjMesh, MissingFileNamesThePath) {
    const std::string path = test::data_path("obj/no_such_mesh.obj");
    EXPECT_EQ(error_of(path), path + ": no such file");
}

TEST(ObjMesh, FaceIndexOutOfRangeNamesFileAndLine) {
    test::ScratchDir dir;
    const std::string tri = dir.write("bad_tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    EXPECT_EQ(error_of(tri), tri + ":4: face vertex index 4 out of range (3 vertices)");
    // tinyobjloader silently drops polygons with bad indices; reel reports them.
    const std::string quad =
        dir.write("bad_quad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nf 1 2 3 9\n");
    EXPECT_EQ(error_of(quad), quad + ":6: face vertex index 9 out of range (3 vertices)");
    const std::string negative =
        dir.write("bad_neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
    EXPECT_EQ(error_of(negative),
              negative + ":4: face vertex index -4 out of range (3 vertices defined so far)");
}

// tinyobjloader drops such a face with an unlocated "Degenerated face found"; reel names the
// line, also when other faces would still make a mesh.
TEST(ObjMesh, AFaceOfTwoVerticesNamesFileAndLine) {
    test::ScratchDir dir;
    const std::string two = dir.write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n");
    EXPECT_EQ(error_of(two), two + ":5: a face needs at least 3 vertices (got 2)");
    EXPECT_EQ(test::error_text([&] { load_obj_scene(two); }), error_of(two));
    const std::string one = dir.write("one.obj", "v 0 0 0\nv 1 0 0\nf 1\n");
    EXPECT_EQ(error_of(one), one + ":3: a face needs at least 3 vertices (got 1)");
}

TEST(ObjMesh, ParseErrorsAndEmptyFilesNameThePath) {
    test::ScratchDir dir;
    const std::string zero = dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
    const std::string e = error_of(zero);
    EXPECT_EQ(e.rfind(zero + ": cannot parse OBJ: ", 0), 0u) << e;
    EXPECT_NE(e.find("line 4"), std::string::npos) << e;
    const std::string empty = dir.write("points.obj", "v 0 0 0\nv 1 0 0\n");
    EXPECT_EQ(error_of(empty), empty + ": no triangles (2 vertices)");
    const std::string blank = dir.write("blank.obj", "");
    EXPECT_EQ(error_of(blank), blank + ": no triangles (0 vertices)");
}

TEST(ObjMesh, AVertexThatIsNotAFiniteFloatNamesFileAndLine) {
    test::ScratchDir dir;
    const std::string faces = "f 1 2 3\n";
    struct Case {
        const char* vertex;
        const char* message;
    };
    for (const Case& c :
         {Case{"v 1 nan 0", "vertex coordinate 'nan' is not a number"},
          Case{"v NaN 0 0", "vertex coordinate 'NaN' is not a number"},
          Case{"v 1 zero 0", "vertex coordinate 'zero' is not a number"},
          Case{"v inf 0 0", "vertex coordinate 'inf' is not a number"},
          Case{"v 1 2,5 0", "vertex coordinate '2,5' is not a number"},
          Case{"v 0x10 0 0", "vertex coordinate '0x10' is not a number"},
          Case{"v 1e39 0 0", "vertex coordinate 1e39 is beyond the float range"},
          Case{"v 0 -1e400 0", "vertex coordinate -1e400 is beyond the float range"},
          Case{"v 1 2", "a vertex needs x y z (got 2 coordinates)"}}) {
        const std::string path = dir.write(
            "bad.obj", "# a comment\nv 0 0 0\n" + std::string(c.vertex) + "\nv 0 1 0\n" + faces);
        EXPECT_EQ(error_of(path), path + ":3: " + c.message) << c.vertex;
    }
    // What is fine: exponents, signs, a w coordinate, vertex colours, a trailing comment.
    const std::string good =
        dir.write("good.obj", "v -1.5e-3 +2 0.0 1.0\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0 # top\n" + faces);
    EXPECT_EQ(load_obj_triangles(good).size(), 1u);
}

}  // namespace
}  // namespace reel
