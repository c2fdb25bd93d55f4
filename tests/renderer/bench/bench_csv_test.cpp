#include <gtest/gtest.h>

#include "renderer/bench/build_bench.h"
#include "renderer/bench/speed_error.h"

namespace reel {
namespace {

TEST(BuildCsv, ColumnsArePinned) {
    const std::vector<std::string> expected = {
        "frame",           "time_s",           "triangles",      "build_ms",  "build_ms_min",
        "device_ms",       "host_overhead_ms", "large_ms",       "medium_ms", "small_ms",
        "bin_ms",          "split_ms",         "partition_ms",   "other_ms",  "launches",
        "levels",          "bytes_moved",      "sah_cost",       "nodes",     "bytes_floor_ms",
        "launch_floor_ms", "floor_ms",         "ratio_to_floor", "device"};
    EXPECT_EQ(build_csv_columns(), expected);
    EXPECT_EQ(build_levels_csv_columns().front(), "frame");
    EXPECT_EQ(build_levels_csv_columns().back(), "bytes");
}

TEST(SpeedErrorCsv, MarksTheParetoColumn) {
    EXPECT_EQ(speed_error_bvh_columns()[10], "pareto");
    EXPECT_EQ(speed_error_bvh_columns().back(), "pareto_counted");
    EXPECT_EQ(speed_error_image_columns().back(), "pareto");
}

TEST(BuildFloors, BytesOverBandwidthPlusLaunchesTimesLatency) {
    DeviceLimits l;
    l.copy_gb_per_s = 10;  // 10 GB/s = 1e7 bytes per ms
    l.launch_us = 2;
    const BuildFloors f = build_floors(5e7, 100, l);
    EXPECT_DOUBLE_EQ(f.bytes_ms, 5);
    EXPECT_DOUBLE_EQ(f.launch_ms, 0.2);
    EXPECT_DOUBLE_EQ(f.total_ms(), 5.2);
}

}  // namespace
}  // namespace reel
