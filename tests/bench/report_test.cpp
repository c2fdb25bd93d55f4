#include "renderer/bench/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bvh/error.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/csv_table.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/speed_error.h"

namespace reel {
namespace {

class ReportTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = (std::filesystem::temp_directory_path() /
                ("reel_report_test_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name()))
                   .string();
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string path(const char* name) const {
        return (std::filesystem::path(dir_) / name).string();
    }

    void write_machine() const {
        MachineInfo m{"Test CPU 9000", 2, "Test Platform / Test Device", "cpu"};
        DeviceLimits l{10.0, 1 << 20, 2.0, 25.0};
        machine_table(m, l).write(path("machine.csv"));
    }

    std::string dir_;
};

TEST_F(ReportTest, MissingMachineCsvIsAnError) { EXPECT_THROW(report_markdown(dir_), Error); }

TEST_F(ReportTest, NamesTheMachineAndTheMeasuredLimits) {
    write_machine();
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("Test CPU 9000"), std::string::npos);
    EXPECT_NE(md.find("Test Platform / Test Device"), std::string::npos);
    EXPECT_NE(md.find("10.00 GB/s"), std::string::npos);
    EXPECT_NE(md.find("2.00 us back to back"), std::string::npos);
}

TEST_F(ReportTest, BuildTableCarriesFloorsAndRatio) {
    write_machine();
    CsvTable t(build_csv_columns());
    std::vector<std::string> row(build_csv_columns().size(), "1");
    auto set = [&](const char* column, const char* value) { row[t.column(column)] = value; };
    set("frame", "7");
    set("build_ms", "12.5");
    set("bytes_floor_ms", "0.5");
    set("launch_floor_ms", "0.125");
    set("ratio_to_floor", "20");
    set("device", "Test Device");
    t.add_row(row);
    t.write(path("build.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("## Device build per frame"), std::string::npos);
    EXPECT_NE(md.find("| 7 | 1 | 12.50 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 0.500 | 0.125 | 20.0 |"), std::string::npos) << md;
    EXPECT_NE(md.find("Mean measured/floor over 1 frames: 20.0x"), std::string::npos);
}

TEST_F(ReportTest, ScaleRowsGetFloorsFromMachineCsv) {
    write_machine();
    std::ofstream(path("scale.csv"))
        << "mesh,triangles,builder,build_ms_median,build_ms_min,mtris_per_s,sah_cost,device_ms,"
           "large_ms,medium_ms,small_ms,levels,launches,valid,device,bytes_moved\n"
           "m,1000,gpu,3,3,0.33,5,2,0,1,1,10,500,1,dev,2e7\n"
           "m,1000,sweep,9,9,0.11,4.9,0,0,0,0,0,0,1,host,0\n";
    const std::string md = report_markdown(dir_);
    // 2e7 B at 10 GB/s = 2 ms; 500 launches x 2 us = 1 ms; 3 ms measured -> 1.0x.
    EXPECT_NE(md.find("| 20.0 | 2.000 | 1.000 | 1.0 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| - | - | - | - |"), std::string::npos) << md;
}

TEST_F(ReportTest, ParetoRowsAreBold) {
    write_machine();
    CsvTable t(speed_error_image_columns());
    t.add_row({"builtin:demo", "10", "160", "90", "device-float", "4", "5", "0.01", "40", "0.1",
               "0.005", "1"});
    t.add_row({"builtin:demo", "10", "160", "90", "device-float", "1", "9", "0.02", "34", "0.2",
               "0.01", "0"});
    t.write(path("speed_error_image.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("| **device-float** | **4** |"), std::string::npos) << md;
    EXPECT_NE(md.find("| device-float | 1 |"), std::string::npos) << md;
}

TEST_F(ReportTest, WriteReportWritesTheFile) {
    write_machine();
    const std::string written = write_report(dir_);
    EXPECT_EQ(written, path("report.md"));
    EXPECT_TRUE(std::filesystem::exists(written));
}

}  // namespace
}  // namespace reel
