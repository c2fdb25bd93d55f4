#include "renderer/bench/trace_bench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "renderer/bench/embree_anchor.h"

namespace reel {
namespace {

TEST(RayRates, DerivedFromTheThreeConfigurations) {
    // 1e6 primary rays in 10 ms; +1e6 shadow rays cost 5 ms more; the full run adds 0.5e6
    // shadow rays (2.5 ms at the shadow rate) and 0.5e6 secondary rays in the remaining 7.5 ms.
    const RayRates r = derive_ray_rates(10, 15, 25, 1000000, 1000000, 1500000, 500000);
    EXPECT_DOUBLE_EQ(r.primary, 100);
    EXPECT_DOUBLE_EQ(r.shadow, 200);
    EXPECT_NEAR(r.secondary, 500000 / 7.5e3, 1e-9);
}

TEST(RayRates, NoiseThatInvertsADifferenceGivesNan) {
    const RayRates r = derive_ray_rates(10, 9, 25, 1000000, 1000000, 1500000, 500000);
    EXPECT_DOUBLE_EQ(r.primary, 100);
    EXPECT_TRUE(std::isnan(r.shadow));
    EXPECT_TRUE(std::isnan(r.secondary));  // needs the shadow rate
}

TEST(RayRates, NoSecondaryRaysGivesNan) {
    EXPECT_TRUE(std::isnan(derive_ray_rates(10, 15, 15, 100, 100, 100, 0).secondary));
}

TEST(PrimaryRays, OnePerSampleAndTheCentreLooksForward) {
    TraceParams p{};
    p.width = 3;
    p.height = 3;
    p.samples_x = 2;
    p.samples_y = 1;
    p.forward_z = -2;
    p.right_x = 1;
    p.up_y = 1;
    const PrimaryRays rays = primary_rays(p);
    ASSERT_EQ(rays.count(), 18u);
    // Pixel (1, 1), the image centre: its two samples sit at x = 1.25 and 1.75, y = 1.5.
    const std::size_t r = (1 * 3 + 1) * 2;
    EXPECT_LT(rays.dirs[3 * r], 0.0f);
    EXPECT_GT(rays.dirs[3 * (r + 1)], 0.0f);
    EXPECT_FLOAT_EQ(rays.dirs[3 * r + 1], 0.0f);
    for (std::size_t i = 0; i < rays.count(); ++i) {
        const float* d = &rays.dirs[3 * i];
        EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0f, 1e-6f);
    }
}

TEST(TraceCsv, ColumnsTheReportReads) {
    for (const char* c : {"scene", "triangles", "primary_mrays", "shadow_mrays", "secondary_mrays",
                          "anchor_mrays", "reel_over_anchor", "hit_agreement", "cast_mrays",
                          "cast_over_anchor", "cast_over_anchor_no_layout", "cast_agreement"})
        EXPECT_NE(std::find(trace_csv_columns().begin(), trace_csv_columns().end(), c),
                  trace_csv_columns().end())
            << c;
}

}  // namespace
}  // namespace reel
