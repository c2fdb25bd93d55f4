// Every builder asked either way (bvh/builder.h): the device tree of make_device_builder() is
// the host tree of make_builder(), byte for byte, whether or not the caller has the triangles
// on the host too; and the timings say where the build ran.

#include "bvh/builder_adapters.h"

#include <gtest/gtest.h>

#include "bvh/validate.h"
#include "tests/bvh/bvh_fixtures.h"
#include "tests/bvh/device_builder_fixtures.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

using test::same_bytes;
using test::shared_context;

DeviceTriangles on_device(GrowingBuffer& buffer, const std::vector<Triangle>& tris,
                          bool with_host_copy) {
    DeviceTriangles d;
    d.buffer = buffer.upload(shared_context(), tris.data(), tris.size() * sizeof(Triangle),
                             "test triangles");
    d.count = static_cast<int>(tris.size());
    if (with_host_copy) d.host = tris;
    return d;
}

TEST(BuilderAdapters, EveryBuilderGivesTheSameTreeOnTheHostAndOnTheDevice) {
    const std::vector<Triangle> tris = test::random_soup(3000, 21);
    const BuildSettings settings;
    for (const std::string& name : builder_names()) {
        SCOPED_TRACE(name);
        const Bvh host = make_builder(name, settings, &shared_context())->build(tris);
        ASSERT_TRUE(validate(host, tris, settings).ok);
        const auto device = make_device_builder(name, settings, shared_context());
        EXPECT_STREQ(device->name(), name.c_str());
        GrowingBuffer buffer;
        // With the host copy, and without it (a rig posed on the device): a host builder then
        // reads the triangles back.
        for (const bool with_host_copy : {true, false}) {
            const DeviceBvh d = device->build(on_device(buffer, tris, with_host_copy));
            EXPECT_EQ(d.triangles, static_cast<int>(tris.size()));
            EXPECT_TRUE(same_bytes(download(shared_context(), d), host)) << with_host_copy;
            const Bvh nodes = download(shared_context(), d, BvhParts::nodes);
            EXPECT_EQ(nodes.nodes.size(), host.nodes.size());
            EXPECT_TRUE(nodes.tri_indices.empty());
        }
    }
}

TEST(BuilderAdapters, TimingsSayWhereTheBuildRan) {
    const std::vector<Triangle> tris = test::random_soup(2000, 22);
    for (const std::string& name : builder_names()) {
        SCOPED_TRACE(name);
        const auto builder = make_builder(name, BuildSettings{}, &shared_context());
        builder->build(tris);
        const BuildTimings& t = builder->last_timings();
        EXPECT_EQ(t.on_device, builder_needs_device(name));
        EXPECT_EQ(t.reported_ms(), t.on_device ? t.device_ms : t.total_ms);
        EXPECT_GT(t.reported_ms(), 0.0);
        // Only the paper's builder works level by level with a task queue (lbvh's levels are
        // launched blind and counted on the device).
        EXPECT_EQ(builder->last_levels().empty(), name != kDeviceBuilder);
    }
}

TEST(BuilderAdapters, UnknownNamesAreErrorsListingTheKnownOnes) {
    for (auto make : {+[] { make_builder("octree", BuildSettings{}, &shared_context()); },
                      +[] { make_device_builder("octree", BuildSettings{}, shared_context()); }}) {
        const std::string e = test::error_text(make);
        EXPECT_NE(e.find("unknown builder 'octree' (known: gpu, "), std::string::npos) << e;
    }
    EXPECT_THROW(make_builder(kDeviceBuilder, BuildSettings{}, nullptr), InternalError);
}

}  // namespace
}  // namespace reel
