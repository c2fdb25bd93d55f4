#include "sequences/builtin_meshes.h"

#include <gtest/gtest.h>

#include "sequences/mesh_input.h"
#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

// The message load_triangles() rejects `spec` with.
std::string error_of(const std::string& spec) {
    return test::error_text([&] { load_triangles(spec); });
}

TEST(BuiltinSpec, CatalogueNamesEveryMesh) {
    const std::vector<std::string> expected = {
        "sphere-field", "wave", "explode", "one-point",   "identical",     "coplanar",
        "slivers",      "far",  "tiny",    "mixed-scale", "degenerate-mix"};
    EXPECT_EQ(builtin_mesh_names(), expected);
    const std::string help = builtin_meshes_help();
    for (const std::string& name : expected) {
        EXPECT_NE(help.find("builtin:" + name), std::string::npos) << name;
    }
    EXPECT_NE(help.find("builtin:sphere-field:n=100000,seed=1"), std::string::npos) << help;
}

TEST(BuiltinSpec, ParsesKeysWithDefaults) {
    const BuiltinSpec defaults = parse_builtin_spec("builtin:explode");
    EXPECT_EQ(defaults.name, "explode");
    EXPECT_EQ(defaults.value("n"), 20000);
    EXPECT_EQ(defaults.value("scale_growth"), 1e6);
    const BuiltinSpec given = parse_builtin_spec("builtin:explode:scale_growth=2.5,n=1e3");
    EXPECT_EQ(given.value("n"), 1000);
    EXPECT_EQ(given.value("scale_growth"), 2.5);
    EXPECT_EQ(load_triangles("builtin:one-point:n=1e4").size(), 10000u);
    EXPECT_EQ(load_triangles("builtin:identical:n=3").size(), 3u);
}

TEST(BuiltinSpec, RejectsUnknownKeysAndBadValues) {
    EXPECT_EQ(error_of("builtin:sphere-field:x=1"),
              "builtin:sphere-field: unknown key 'x' (keys: n, seed)");
    EXPECT_EQ(error_of("builtin:sphere-field:n=abc"),
              "builtin:sphere-field: bad value 'abc' for key 'n' (expected an integer in "
              "12..50000000)");
    EXPECT_EQ(error_of("builtin:wave:n=12.5"),
              "builtin:wave: bad value '12.5' for key 'n' (expected an integer in 1..50000000)");
    EXPECT_EQ(error_of("builtin:explode:scale_growth=0.5"),
              "builtin:explode: bad value '0.5' for key 'scale_growth' (expected a number in "
              "1..1e+15)");
    EXPECT_NE(error_of("builtin:coplanar:seed=-1").find("bad value '-1' for key 'seed'"),
              std::string::npos);
    EXPECT_NE(error_of("builtin:wave:n=").find("bad value '' for key 'n'"), std::string::npos);
    EXPECT_NE(error_of("builtin:wave:n=1e100").find("bad value"), std::string::npos);
    EXPECT_NE(error_of("builtin:wave:n=nan").find("bad value"), std::string::npos);
    EXPECT_NE(error_of("builtin:wave:n= 5").find("bad value ' 5'"), std::string::npos);
    EXPECT_EQ(error_of("builtin:wave:n=5,n=6"), "builtin:wave: key 'n' given twice");
    EXPECT_EQ(error_of("builtin:wave:n"), "builtin:wave: expected key=value, got 'n' (keys: n)");
    EXPECT_EQ(error_of("builtin:wave:"), "builtin:wave: expected key=value, got '' (keys: n)");
    EXPECT_EQ(error_of("builtin:wave:n=5,"), "builtin:wave: expected key=value, got '' (keys: n)");
    EXPECT_EQ(error_of("builtin:one-point:seed=1"),
              "builtin:one-point: unknown key 'seed' (keys: n)");
}

TEST(BuiltinSpec, RejectsUnknownNamesListingTheBuiltins) {
    const std::string e = error_of("builtin:sphere");
    EXPECT_EQ(e.rfind("builtin:sphere: unknown builtin mesh 'sphere' (builtins: sphere-field, "
                      "wave, explode,",
                      0),
              0u)
        << e;
    EXPECT_NE(e.find("degenerate-mix)"), std::string::npos) << e;
    EXPECT_EQ(error_of("builtin:").rfind("builtin: missing mesh name (builtins: sphere-field,", 0),
              0u);
}

TEST(MeshInput, DispatchesBySpec) {
    EXPECT_EQ(load_triangles("builtin:wave:n=200").size(), 200u);
    EXPECT_EQ(load_triangles(test::data_path("obj/teapot.obj")).size(), 992u);
    EXPECT_EQ(load_triangles(test::data_path("gltf/Box/Box.glb")).size(), 12u);
    EXPECT_EQ(load_triangles(test::data_path("gltf/Triangle/Triangle.gltf")).size(), 1u);

    // Extensions are matched case-insensitively.
    test::ScratchDir dir;
    const std::string upper = dir.write("TRI.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(load_triangles(upper).size(), 1u);

    const std::string ply = dir.write("mesh.ply", "ply\n");
    const std::string e = error_of(ply);
    EXPECT_EQ(e.rfind(ply + ": unsupported mesh input", 0), 0u) << e;
    EXPECT_NE(e.find("sphere-field"), std::string::npos) << e;
}

}  // namespace
}  // namespace reel
