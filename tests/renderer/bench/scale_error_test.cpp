// `reel bench scale`'s image error of a tree against the reference tree's (the hit mismatch,
// the RMSE that must agree with `reel compare`'s), the reference chosen, the candidates CSV
// and the two plots' points (drawn without gnuplot: their data files are checked).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kernels/host/error.h"
#include "renderer/bench/image_error.h"
#include "renderer/bench/scale_bench.h"
#include "renderer/bench/scale_plots.h"
#include "renderer/bench/tree_error.h"
#include "renderer/plot/csv_table.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

TEST(HitMismatch, CountsRaysWhoseTriangleDiffers) {
    // A miss (-1) against a hit counts; two misses agree.
    const std::vector<int> reference = {0, 1, 2, -1, -1, 5, 6, 7};
    const std::vector<int> tree = {0, 1, 3, -1, 4, 5, 6, 7};
    EXPECT_DOUBLE_EQ(hit_mismatch(tree, reference), 2.0 / 8.0);
    EXPECT_DOUBLE_EQ(hit_mismatch(reference, reference), 0.0);
    EXPECT_DOUBLE_EQ(hit_mismatch({}, {}), 0.0);
}

TEST(HitMismatch, OtherRaysAreAnInternalError) {
    EXPECT_THROW(hit_mismatch(std::vector<int>{1, 2}, std::vector<int>{1}), InternalError);
}

Image image_of(int width, int height, float value) {
    return {width, height, std::vector<float>(std::size_t(4) * width * height, value)};
}

TEST(RgbRmse, OverRgbWithoutAlpha) {
    Image a = image_of(2, 1, 0.5f), b = image_of(2, 1, 0.5f);
    a.rgba[3] = 9;  // alpha is coverage, not radiance: not counted
    EXPECT_DOUBLE_EQ(rgb_rmse(a, b), 0.0);
    a.rgba[0] = 1.5f;  // one of six samples off by 1
    EXPECT_DOUBLE_EQ(rgb_rmse(a, b), std::sqrt(1.0 / 6.0));
}

TEST(RgbRmse, MeasuresWhatReelCompareMeasures) {
    Image a = image_of(3, 2, 0.25f), b = image_of(3, 2, 0.5f);
    a.rgba[1] = 2;
    a.rgba[6] = std::numeric_limits<float>::quiet_NaN();  // counted as 0 on that side
    b.rgba[13] = std::numeric_limits<float>::infinity();
    a.rgba[7] = 4;  // alpha
    EXPECT_NEAR(rgb_rmse(a, b), compare_images(a, b).rmse, 1e-6);
    EXPECT_GT(rgb_rmse(a, b), 0.3);
}

TEST(RgbRmse, OtherSizesAreAnError) {
    EXPECT_THROW(rgb_rmse(image_of(2, 1, 0), image_of(1, 2, 0)), Error);
}

TEST(ErrorReference, SweepElseGpuElseNone) {
    EXPECT_EQ(error_reference_builder({"gpu", "binned-cpu", "sweep"}), "sweep");
    EXPECT_EQ(error_reference_builder({"lbvh", "gpu", "binned-cpu"}), "gpu");
    EXPECT_EQ(error_reference_builder({"lbvh", "binned-cpu", "embree-scene"}), "");
}

TEST(ScaleCsv, EndsWithTheImageErrorColumns) {
    const std::vector<std::string>& c = scale_csv_columns();
    ASSERT_GE(c.size(), 6u);
    EXPECT_EQ(std::vector<std::string>(c.end() - 6, c.end()),
              (std::vector<std::string>{"whitted_ms_spp1", "whitted_ms_spp4", "whitted_ms_spp16",
                                        "error_reference", "hit_mismatch", "whitted_rmse_spp4"}));
}

constexpr const char* kHeader = "candidate,scene,triangles,build_ms,sah_over_sweep,note\n";

// The message of the Error that reading `text` as a candidates file throws; "" if none.
std::string candidates_error(const ScratchDir& dir, const std::string& text) {
    const std::string path = dir / "candidates.csv";
    test::write_text(path, text);
    try {
        read_candidates(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(ReadCandidates, ReadsEveryRow) {
    ScratchDir dir;
    test::write_text(dir / "c.csv", std::string(kHeader) +
                                        "lbvh-wide,builtin:sphere-field,1000000,47,1.216,"
                                        "lbvh + direct 8-wide writes; not merged\n"
                                        "other,teapot.obj,992,0.5,1.1,\n");
    const std::vector<CandidatePoint> c = read_candidates(dir / "c.csv");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].candidate, "lbvh-wide");
    EXPECT_EQ(c[0].scene, "builtin:sphere-field");
    EXPECT_EQ(c[0].triangles, 1000000);
    EXPECT_DOUBLE_EQ(c[0].build_ms, 47);
    EXPECT_DOUBLE_EQ(c[0].sah_over_sweep, 1.216);
    EXPECT_EQ(c[0].note, "lbvh + direct 8-wide writes; not merged");
    EXPECT_EQ(c[1].note, "");
}

TEST(ReadCandidates, TheRecordedFileReads) {
    const std::vector<CandidatePoint> c =
        read_candidates(std::string(REEL_SOURCE_DIR) + "/renderer/bench/results/candidates.csv");
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].candidate, "lbvh-wide");
}

TEST(ReadCandidates, BadFilesNameTheFileAndTheFault) {
    ScratchDir dir;
    const std::string path = dir / "candidates.csv";
    EXPECT_THROW(read_candidates(dir / "missing.csv"), Error);
    const std::string header = candidates_error(dir, "candidate,scene,triangles,build_ms\n");
    EXPECT_EQ(header.find(path + ": the header is 'candidate,scene,triangles,build_ms', expected "),
              0u)
        << header;
    const std::string word = candidates_error(dir, std::string(kHeader) + "a,s,1000,fast,1.2,\n");
    EXPECT_EQ(word.find(path + ": row 1, column 'build_ms' is not a number: 'fast'"), 0u) << word;
    const std::string nan = candidates_error(dir, std::string(kHeader) + "a,s,1000,5,nan,\n");
    EXPECT_EQ(nan.find(path + ": row 1, column 'sah_over_sweep' must be a positive number"), 0u)
        << nan;
    const std::string part = candidates_error(dir, std::string(kHeader) + "a,s,1000.5,5,1.2,\n");
    EXPECT_EQ(part.find(path + ": row 1, column 'triangles' must be a whole number"), 0u) << part;
    const std::string name = candidates_error(dir, std::string(kHeader) + ",s,1000,5,1.2,\n");
    EXPECT_EQ(name.find(path + ": row 1: the candidate and the scene must be named"), 0u) << name;
    const std::string ragged = candidates_error(dir, std::string(kHeader) + "a,s,1000,5\n");
    EXPECT_EQ(ragged.find(path + ":2: 4 cells"), 0u) << ragged;
    EXPECT_EQ(candidates_error(dir, std::string(kHeader)), "");  // no points: none drawn
}

// A scale.csv of two sizes: gpu and sweep with trees, an anchor without (no SAH / sweep).
void write_scale_csv(const std::string& path) {
    CsvTable t(scale_csv_columns());
    auto row = [&](const char* triangles, const char* builder, const char* build_ms,
                   const char* sah_over_sweep, const char* frame_ms, const char* mismatch,
                   const char* rmse, bool instanced = false) {
        std::vector<std::string> cells(scale_csv_columns().size(), "nan");
        auto set = [&](const char* column, const char* value) { cells[t.column(column)] = value; };
        set("mesh", instanced ? "instanced:bunny.obj+teapot.obj" : "builtin:sphere-field");
        set("source", instanced ? "instanced" : "procedural");
        set("triangles", triangles);
        set("builder", builder);
        set("build_ms_median", build_ms);
        set("sah_over_sweep", sah_over_sweep);
        set("frame_ms", frame_ms);
        set("error_reference", "sweep");
        set("hit_mismatch", mismatch);
        set("whitted_rmse_spp4", rmse);
        t.add_row(cells);
    };
    row("1000", "gpu", "2", "1.01", "3", "0.0002", "0.001");
    row("1000", "sweep", "20", "1", "21", "0", "0");
    row("1000", "embree-scene-low", "1", "nan", "2", "nan", "nan");
    row("1000000", "gpu", "200", "1.02", "230", "0.0005", "0.003");
    row("103928", "gpu", "20", "1.01", "25", "0", "0", true);
    t.write(path);
}

class ScalePlotsTest : public ::testing::Test {
  protected:
    void SetUp() override { write_scale_csv(dir_ / "scale.csv"); }
    ScratchDir dir_;
    const ScratchDir empty_{"empty_path"};
    const test::ScopedEnv no_gnuplot_{"PATH", empty_.path().string()};
};

TEST_F(ScalePlotsTest, FrameErrorIsFrameAgainstSahOverSweepWithTheWorstErrorInTheKey) {
    EXPECT_FALSE(plot_scale_frame_error(dir_.path().string()));  // no gnuplot: data and script
    const std::string dat = test::read_text(dir_ / "scale_frame_error.dat");
    EXPECT_NE(dat.find("# gpu, sphere-field (mismatch <= 0.0005, rmse <= 0.003)\n1.01 3 "
                       "\"1K\"\n1.02 230 \"1.0M\"\n"),
              std::string::npos)
        << dat;
    EXPECT_NE(dat.find("# sweep, sphere-field (mismatch <= 0, rmse <= 0)\n"), std::string::npos)
        << dat;
    EXPECT_EQ(dat.find("embree-scene-low"), std::string::npos) << dat;  // no SAH / sweep
    // Instanced meshes are one scene, "instanced"; uneven counts are labelled rounded.
    EXPECT_NE(dat.find("# gpu, instanced (mismatch <= 0, rmse <= 0)\n1.01 25 \"104K\"\n"),
              std::string::npos)
        << dat;
    const std::string gp = test::read_text(dir_ / "scale_frame_error.gp");
    EXPECT_NE(gp.find("set logscale y\n"), std::string::npos) << gp;
    EXPECT_NE(gp.find("using 1:2:3 with labels"), std::string::npos) << gp;
    // The keys name the worst errors: long, so below the plot rather than beside it.
    EXPECT_NE(gp.find("set key below\n"), std::string::npos) << gp;
}

TEST_F(ScalePlotsTest, FrontIsBuildAgainstSahOverSweepWithTheCandidates) {
    const CandidatePoint lbvh_wide = {"lbvh-wide", "builtin:sphere-field", 1000000, 47, 1.216,
                                      "not merged"};
    EXPECT_FALSE(plot_scale_front(dir_.path().string(), {lbvh_wide}));
    const std::string dat = test::read_text(dir_ / "scale_front.dat");
    EXPECT_NE(dat.find("# gpu, sphere-field\n1.01 2 \"1K\"\n1.02 200 \"1.0M\"\n"),
              std::string::npos)
        << dat;
    EXPECT_NE(dat.find("# lbvh-wide, sphere-field (candidate, not kept)\n1.216 47 \"1.0M\"\n"),
              std::string::npos)
        << dat;
    // The candidate's open circle in a colour of its own (gpu 1, sweep 2).
    const std::string gp = test::read_text(dir_ / "scale_front.gp");
    EXPECT_NE(gp.find("with points pointsize 1.8 pointtype 6 linecolor 3 title \"lbvh-wide"),
              std::string::npos)
        << gp;
}

TEST(ScalePlots, AnOlderScaleCsvHasNoPoints) {
    ScratchDir dir;
    const ScratchDir empty("empty_path");
    const test::ScopedEnv no_gnuplot("PATH", empty.path().string());
    test::write_text(dir / "scale.csv",
                     "mesh,triangles,builder,build_ms_median,sah_over_sweep\nm,1000,gpu,2,1.01\n");
    EXPECT_FALSE(plot_scale_frame_error(dir.path().string()));
    EXPECT_FALSE(plot_scale_front(dir.path().string(), {}));
    EXPECT_EQ(test::read_text(dir / "scale_front.dat"), "");
}

}  // namespace
}  // namespace reel
