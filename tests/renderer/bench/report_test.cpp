#include "renderer/bench/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "kernels/host/error.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/gpu_time_model.h"
#include "renderer/bench/scale_bench.h"
#include "renderer/bench/scale_report.h"
#include "renderer/bench/speed_error.h"
#include "renderer/plot/csv_table.h"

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

// `reel bench scale` without the gpu builder opens no device: its machine.csv names the CPU
// only, and the report says so instead of printing limits nobody measured.
TEST_F(ReportTest, MachineCsvWithoutADevice) {
    write_host_machine_csv(dir_);
    const CsvTable machine = CsvTable::read(path("machine.csv"));
    ASSERT_EQ(machine.row_count(), 1u);
    EXPECT_EQ(machine.cell(0, "device"), "");
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("- OpenCL device: none."), std::string::npos) << md;
    EXPECT_NE(md.find("no device limits were measured"), std::string::npos) << md;
    EXPECT_EQ(md.find("GB/s"), std::string::npos) << md;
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

TEST_F(ReportTest, OlderScaleCsvGetsFloorsFromMachineCsv) {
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

// scale.csv rows as `reel bench scale` writes them, cells by column name; unnamed cells "0".
class ScaleCsv {
  public:
    ScaleCsv& row(const char* mesh, const char* source, const char* triangles, const char* builder,
                  const char* ms, const char* mtris, const char* ratio, const char* sah,
                  const char* device) {
        rows_.emplace_back(scale_csv_columns().size(), "0");
        with("mesh", mesh).with("source", source).with("triangles", triangles);
        with("builder", builder).with("build_ms_median", ms).with("build_ms_min", ms);
        with("mtris_per_s", mtris).with("ratio_to_embree", ratio).with("sah_cost", sah);
        with("sah_over_sweep", "nan").with("valid", "1").with("device", device);
        return *this;
    }
    // Sets one more cell of the last row.
    ScaleCsv& with(const char* column, const char* value) {
        rows_.back()[CsvTable(scale_csv_columns()).column(column)] = value;
        return *this;
    }
    void write(const std::string& path) const {
        CsvTable table(scale_csv_columns());
        for (const auto& cells : rows_) table.add_row(cells);
        table.write(path);
    }

  private:
    std::vector<std::vector<std::string>> rows_;
};

TEST_F(ReportTest, ScaleRowsKeepTheFloorsOfTheirOwnRun) {
    write_machine();  // 10 GB/s and 2 us would give a 2 ms bytes floor and 1 ms launch floor
    ScaleCsv()
        .row("m", "procedural", "1000", "gpu", "45", "0.02", "nan", "5", "dev")
        .with("launches", "500")
        .with("bytes_moved", "2e7")
        .with("bytes_floor_ms", "4")
        .with("launch_floor_ms", "0.5")
        .with("ratio_to_floor", "10")
        .write(path("scale.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("| 20.0 | 4.000 | 0.500 | 10.0 |"), std::string::npos) << md;
}

TEST_F(ReportTest, ScaleSectionSetsBuildersSideBySide) {
    write_machine();
    ScaleCsv()
        .row("builtin:sphere-field", "procedural", "170000", "gpu", "50", "3.4", "2", "10",
             "Test Device")
        .row("builtin:sphere-field", "procedural", "170000", "embree", "25", "6.8", "1", "9.9",
             "host")
        .row("builtin:sphere-field", "procedural", "170000", "embree-medium", "20", "8.5", "0.8",
             "10.5", "host")
        .row("builtin:sphere-field", "procedural", "170000", "sweep", "100", "1.7", "4", "9.8",
             "host")
        .row("bunny.obj", "file", "3674", "gpu", "4", "0.92", "4", "7", "Test Device")
        .row("bunny.obj", "file", "3674", "embree", "1", "3.67", "1", "6.9", "host")
        .write(path("scale.csv"));
    const std::string md = report_markdown(dir_);
    // One row per point; gpu / embree = 50 / 25, gpu / embree-medium = 50 / 20, SAH / sweep
    // = 10 / 9.8; the file has no sweep or embree-medium row.
    EXPECT_NE(md.find("| mesh | triangles | gpu ms | embree ms | embree-medium ms | sweep ms | gpu "
                      "Mtris/s | gpu time / embree | gpu time / embree-medium | gpu SAH / sweep |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| builtin:sphere-field | 170000 | 50.00 | 25.00 | 20.00 | 100.00 | 3.40 | "
                      "2.00 | 2.50 | 1.020 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| bunny.obj | 3674 | 4.00 | 1.00 | - | - | 0.92 | 4.00 | - | - |"),
              std::string::npos)
        << md;
    // The long table keeps every row with its ratio to embree.
    EXPECT_NE(md.find("| bunny.obj | 3674 | gpu | 4.00 | 0.92 | 4.000 |"), std::string::npos) << md;
}

TEST_F(ReportTest, ScaleSectionSetsGpuBesideBothEmbreeSceneAnchors) {
    write_machine();
    ScaleCsv()
        .row("m", "instanced", "1000000", "gpu", "130", "7.69", "nan", "10", "Test Device")
        .with("ratio_to_embree_scene", "0.788")
        .with("ratio_to_embree_scene_low", "3.25")
        .with("cast_ms", "nan")
        .row("m", "instanced", "1000000", "embree-scene", "165", "6.06", "nan", "nan", "host")
        .with("ratio_to_embree_scene", "1")
        .with("ratio_to_embree_scene_low", "4.125")
        .with("cast_ms", "16")
        .with("cast_rays", "230400")
        .row("m", "instanced", "1000000", "embree-scene-low", "40", "25", "nan", "nan", "host")
        .with("ratio_to_embree_scene", "0.242")
        .with("ratio_to_embree_scene_low", "1")
        .with("cast_ms", "20")
        .with("cast_rays", "230400")
        .write(path("scale.csv"));
    const std::string md = report_markdown(dir_);
    // gpu / embree-scene-low = 130 / 40, gpu / embree-scene = 130 / 165; the LOW scene first.
    EXPECT_NE(md.find("| gpu Mtris/s | gpu time / embree-scene-low | gpu time / embree-scene |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| m | 1000000 | 130.00 | 165.00 | 40.00 | 7.69 | 3.25 | 0.79 |"),
              std::string::npos)
        << md;
    // The long table: each row's ratio to the LOW scene, and the anchors' casts.
    EXPECT_NE(md.find("| x embree-scene | x embree-scene-low | cast ms | SAH |"), std::string::npos)
        << md;
    EXPECT_NE(md.find("| m | 1000000 | embree-scene-low | 40.00 | 25.00 | n/a | 0.242 | 1.000 | "
                      "20.00 |"),
              std::string::npos)
        << md;
}

TEST_F(ReportTest, ScaleSectionSetsThePaperBesideTheNearestGpuPoint) {
    write_machine();
    ScaleCsv()
        .row("builtin:sphere-field", "procedural", "170000", "gpu", "50", "3.4", "2", "10",
             "Test Device")
        .row("builtin:sphere-field", "procedural", "170000", "embree", "25", "6.8", "1", "9.9",
             "host")
        .row("dragon.obj", "file", "300000", "gpu", "90", "3.33", "nan", "10", "Test Device")
        .row("builtin:sphere-field", "procedural", "3000000", "gpu", "900", "3.33", "nan", "10",
             "Test Device")
        .write(path("scale.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("### Against the paper (orientation, not a ratio)"), std::string::npos) << md;
    EXPECT_NE(md.find("GTX 480"), std::string::npos);
    EXPECT_NE(md.find("Test Platform / Test Device"), std::string::npos);
    // 174K: the 170000 point (Mtris/s of the paper: 174000 / 40 ms = 4.35); 284K: the 300000
    // file is nearer than 170000; 2.2M and 3.2M: the 3M point, which has no embree row.
    EXPECT_NE(md.find("| 174K | 40 | 4.35 | builtin:sphere-field | 170000 | 50.00 | 3.40 | Test "
                      "Device | 25.00 |"),
              std::string::npos)
        << md;
    EXPECT_NE(
        md.find("| 284K | 68 | 4.18 | dragon.obj | 300000 | 90.00 | 3.33 | Test Device | - |"),
        std::string::npos)
        << md;
    EXPECT_NE(md.find("| 2.2M | 362 | 6.08 | builtin:sphere-field | 3000000 | 900.00 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| 3.2M | 697 | 4.59 | builtin:sphere-field | 3000000 | 900.00 |"),
              std::string::npos)
        << md;
}

TEST_F(ReportTest, PaperRowsWithoutAComparableGpuPointSaySo) {
    write_machine();
    ScaleCsv()
        .row("builtin:sphere-field", "procedural", "1000", "gpu", "1", "1", "nan", "5", "Dev")
        .row("builtin:sphere-field", "procedural", "174000", "embree", "25", "6.96", "1", "9",
             "host")
        .write(path("scale.csv"));
    const std::string md = report_markdown(dir_);
    std::size_t rows = 0;
    for (std::size_t at = md.find("no gpu point within 2x"); at != std::string::npos;
         at = md.find("no gpu point within 2x", at + 1))
        ++rows;
    EXPECT_EQ(rows, paper_figures().size()) << md;  // an embree row alone does not count
}

TEST_F(ReportTest, ParetoSettingsAreNamed) {
    write_machine();
    CsvTable t(speed_error_bvh_columns());
    // ... pareto, build_bytes, node visits, triangle tests, work per ray, pareto_counted
    t.add_row({"s", "100", "16", "4", "5", "10", "9.9", "0.01", "7", "12", "1", "3e6", "9", "4",
               "13", "0"});
    t.add_row({"s", "100", "4", "1", "9", "11", "9.9", "0.11", "9", "18", "0", "1e6", "12", "2",
               "14", "1"});
    t.add_row({"s", "100", "64", "2", "8", "10", "9.9", "0.01", "6", "14", "1", "4e6", "8", "3",
               "11", "1"});
    t.write(path("speed_error_bvh.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("On the Pareto front (2 of 3): bins 16 / leaf 4 and bins 64 / leaf 2."),
              std::string::npos)
        << md;
    EXPECT_NE(
        md.find("On the counted Pareto front (2 of 3): bins 4 / leaf 1 and bins 64 / leaf 2."),
        std::string::npos)
        << md;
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

// gpu_model.csv: the prediction's terms, the assumptions with the GPU's numbers, and the
// verdict at the point nearest 1M triangles against the 2 ms goal.
TEST_F(ReportTest, GpuModelSectionJudgesThePointNearestAMillion) {
    write_machine();
    GpuBuildPrediction near, far;
    near.memory_ms = 2.5, near.launch_ms = 0.4, near.launches = 90, near.levels = 17;
    far.memory_ms = 0.1;
    const GpuSpec& gpu = gpu_spec("h100-sxm");
    CsvTable t(gpu_model_csv_columns());
    t.add_row(gpu_model_csv_row("builtin:sphere-field:n=100000", 0, 100000, gpu, far, 17, "cpu"));
    t.add_row(
        gpu_model_csv_row("builtin:sphere-field:n=1000000", 0, 1000000, gpu, near, 160, "cpu"));
    t.write(path("gpu_model.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("## Predicted device build on a GPU"), std::string::npos) << md;
    EXPECT_NE(md.find("3350 GB/s published DRAM bandwidth, 132 SMs"), std::string::npos) << md;
    EXPECT_NE(md.find("| builtin:sphere-field:n=1000000 | gpu | 0 | 1000000 | 2.500 | 0.400 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("At 1000000 triangles the model predicts 2.90 ms for `gpu` on the NVIDIA "
                      "H100 SXM5 80 GB against the goal of < 2 ms: over it."),
              std::string::npos)
        << md;
    EXPECT_EQ(md.find("The lbvh rows"), std::string::npos) << "no lbvh row, no lbvh model";
}

// lbvh rows beside gpu's: each builder's verdict at its point nearest 1M, and lbvh's
// assumptions (its shape, which is not implemented).
TEST_F(ReportTest, GpuModelSectionJudgesEachBuilder) {
    write_machine();
    const GpuSpec& gpu = gpu_spec("h100-sxm");
    GpuBuildPrediction paper, morton;
    paper.memory_ms = 1.0, paper.launch_ms = 0.5;
    morton.builder = "lbvh", morton.memory_ms = 0.25, morton.launch_ms = 1.0;
    CsvTable t(gpu_model_csv_columns());
    t.add_row(
        gpu_model_csv_row("builtin:sphere-field:n=1000000", 0, 1000000, gpu, paper, 160, "cpu"));
    t.add_row(
        gpu_model_csv_row("builtin:sphere-field:n=1000000", 0, 1000000, gpu, morton, 40, "cpu"));
    t.add_row(gpu_model_csv_row("builtin:sphere-field:n=100000", 0, 100000, gpu, morton, 4, "cpu"));
    t.write(path("gpu_model.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("| builtin:sphere-field:n=1000000 | lbvh | 0 | 1000000 | 0.250 | 1.000 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("predicts 1.50 ms for `gpu` on the NVIDIA H100 SXM5 80 GB against the "
                      "goal of < 2 ms: inside it"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("At 1000000 triangles the model predicts 1.25 ms for `lbvh`"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("The lbvh rows"), std::string::npos) << md;
    EXPECT_NE(md.find("not implemented"), std::string::npos) << md;
}

// A gpu_model.csv written before the builder column: its rows are the gpu builder's.
TEST_F(ReportTest, GpuModelSectionReadsFilesWithoutABuilderColumn) {
    write_machine();
    const GpuSpec& gpu = gpu_spec("h100-sxm");
    GpuBuildPrediction near;
    near.memory_ms = 1.0;
    std::vector<std::string> columns = gpu_model_csv_columns();
    std::vector<std::string> row =
        gpu_model_csv_row("builtin:sphere-field:n=1000000", 0, 1000000, gpu, near, 160, "cpu");
    ASSERT_EQ(columns.back(), "builder");
    columns.pop_back(), row.pop_back();
    CsvTable t(columns);
    t.add_row(row);
    t.write(path("gpu_model.csv"));
    const std::string md = report_markdown(dir_);
    EXPECT_NE(md.find("| builtin:sphere-field:n=1000000 | gpu | 0 | 1000000 | 1.000 |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("predicts 1.00 ms for `gpu`"), std::string::npos) << md;
}

}  // namespace
}  // namespace reel
