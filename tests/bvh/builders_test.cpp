// Every builder on every test mesh: the assets in ../shared/data, the procedural meshes and
// the numerically hard cases. Each BVH must validate; the device builder must equal the
// binned-cpu builder byte for byte and stay within 5% of the sweep oracle's SAH cost.
//
// The one exception, measured and kept honest: where Embree's binned builder (independent
// code) is itself more than 5% above sweep, the gap belongs to binning over centroids, not to
// us, and the device builder must instead be within 2% of Embree. Two meshes need it:
// TransmissionRoughnessTest (sweep 13.90, embree 15.86, gpu 16.78: sweep's best root split
// separates triangles with equal centroids, which no centroid bin can) and builtin:far
// (coordinates at 1e6 quantised to 1/16, so many centroids coincide).

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "bvh/builder.h"
#include "bvh/gpu_builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "sequences/builtin_meshes.h"
#include "sequences/mesh_input.h"
#include "tests/bvh/device_builder_fixtures.h"

namespace reel {
namespace {

using test::gpu_builder;
using test::same_bytes;
using test::shared_context;

std::vector<std::string> test_meshes() {
    std::vector<std::string> specs;
    namespace fs = std::filesystem;
    for (const auto& entry : fs::recursive_directory_iterator(REEL_SHARED_DATA_DIR)) {
        const std::string ext = entry.path().extension().string();
        if (ext == ".glb" || ext == ".gltf" || ext == ".obj") specs.push_back(entry.path().string());
    }
    std::sort(specs.begin(), specs.end());
    for (const BuiltinMeshInfo& mesh : builtin_meshes()) {
        std::string spec = "builtin:" + mesh.name;
        for (const BuiltinKey& key : mesh.keys)
            if (key.name == "n") spec += ":n=5000";  // big enough for all three stages
        specs.push_back(spec);
    }
    specs.push_back("builtin:sphere-field:n=40000");
    return specs;
}

class EveryBuilder : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBuilder, ValidAndWithinFivePercentOfSweep) {
    const std::vector<Triangle> tris = load_triangles(GetParam(), 0.5);
    const BuildSettings settings;
    // Stage thresholds scaled down, so a few thousand triangles pass through every stage.
    BuildSettings staged = settings;
    staged.large_threshold = 2048;
    staged.small_threshold = 64;

    std::map<std::string, Bvh> built;
    for (const std::string& name : builder_names()) {
        SCOPED_TRACE(name);
        const auto builder = make_builder(name, settings, &shared_context());
        built[name] = builder->build(tris);
        const ValidationReport r = validate(built[name], tris, settings);
        EXPECT_TRUE(r.ok) << to_string(r);
    }
    ASSERT_TRUE(built.count("embree")) << "the quality test needs the Embree baseline";
    const double oracle = sah_cost(built["sweep"], settings);
    const double embree = built.count("embree") ? sah_cost(built["embree"], settings) : oracle;
    for (const char* name : {"gpu", "binned-cpu"}) {
        const double cost = sah_cost(built[name], settings);
        if (embree <= 1.05 * oracle)
            EXPECT_LE(cost, 1.05 * oracle + 1e-9) << name << ": sweep " << oracle;
        else
            EXPECT_LE(cost, 1.02 * embree + 1e-9) << name << ": embree " << embree
                                                  << ", sweep " << oracle;
    }
    EXPECT_TRUE(same_bytes(built["gpu"], built["binned-cpu"]));

    DownloadingBuilder staged_gpu = gpu_builder(staged);
    const auto staged_cpu = make_builder("binned-cpu", staged);
    const Bvh g = staged_gpu.build(tris);
    EXPECT_TRUE(validate(g, tris, staged).ok);
    EXPECT_TRUE(same_bytes(g, staged_cpu->build(tris)));
}

INSTANTIATE_TEST_SUITE_P(Meshes, EveryBuilder, ::testing::ValuesIn(test_meshes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name =
                                 std::filesystem::path(info.param).filename().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(GpuBuilderScale, MillionTrianglesMatchBinnedCpu) {
    const std::vector<Triangle> tris = load_triangles("builtin:sphere-field:n=1000000");
    const BuildSettings settings;
    DownloadingBuilder gpu = gpu_builder(settings);
    const Bvh g = gpu.build(tris);
    const ValidationReport r = validate(g, tris, settings);
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_TRUE(same_bytes(g, make_builder("binned-cpu", settings)->build(tris)));
    EXPECT_GT(gpu.last_timings().large_ms, 0.0);  // 1M triangles reach the large stage
}

}  // namespace
}  // namespace reel
