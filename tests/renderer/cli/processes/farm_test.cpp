// A render farm simulated locally: the same small job rendered by one process (--shard 0/1) and
// by four concurrent shard processes on the same output folder, as a Slurm array or a
// Kubernetes Indexed Job would run them (configs/farm/), then `reel stats merge`. The frames
// must hold the same pixels (EXR headers differ in their timing attributes) and the merged CSVs
// the same rows apart from timing columns.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <memory>
#include <regex>
#include <sstream>

#include "renderer/batch/stats_csv.h"
#include "tests/support/demo_job.h"
#include "tests/support/reel_process.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ReelProcess;
using test::ScratchDir;

constexpr int kFrames = 8;

std::vector<float> pixels_of(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in) return {};
    std::vector<float> px(static_cast<std::size_t>(in->spec().width) * in->spec().height *
                          in->spec().nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

// The CSV's rows with the timing columns (which differ from run to run) blanked.
std::vector<std::string> rows_without_timings(const std::string& path) {
    const std::vector<std::string>& columns = stats_csv_columns();
    std::vector<bool> timing;
    for (const std::string& c : columns)
        timing.push_back(c == "mrays_per_s" || (c.size() > 3 && c.substr(c.size() - 3) == "_ms"));
    std::stringstream ss(test::read_text(path));
    std::vector<std::string> rows;
    for (std::string line; std::getline(ss, line);) {
        std::stringstream fields(line);
        std::string row, field;
        for (std::size_t i = 0; std::getline(fields, field, ','); ++i)
            row += (i ? "," : "") + (i < timing.size() && timing[i] ? std::string("*") : field);
        rows.push_back(row);
    }
    return rows;
}

TEST(Farm, FourShardProcessesEqualOneProcess) {
    ScratchDir dir;
    test::write_text(dir / "job.yaml", test::demo_job_yaml(kFrames, 48, 27, 1, "single"));
    const std::string job = dir / "job.yaml";

    // One process does everything; its stdout is a file, so progress is plain log lines.
    ASSERT_EQ(
        test::run_reel({"render", job, "--shard", "0/1"}, dir / "single.out", dir / "single.err"),
        0)
        << test::read_text(dir / "single.err");
    const std::string log = test::read_text(dir / "single.out");
    EXPECT_EQ(log.find('\r'), std::string::npos);
    EXPECT_TRUE(std::regex_search(log, std::regex("(^|\n)frame 0 \\[1/8\\] \\d+ tris  build "
                                                  "[0-9.]+ ms  trace [0-9.]+ ms  .* frames/s  "
                                                  "eta \\d+s\n")))
        << log;
    EXPECT_NE(log.find("\nrendered 8 of 8 frames (0 skipped) in "), std::string::npos) << log;
    EXPECT_NE(log.find("\n  mean SAH cost "), std::string::npos) << log;

    // Four concurrent shard processes write into one folder; shard 3 is --quiet.
    {
        std::vector<std::unique_ptr<ReelProcess>> shards;
        for (int i = 0; i < 4; ++i) {
            std::vector<std::string> args = {"render",  job,
                                             "--shard", std::to_string(i) + "/4",
                                             "--set",   "output.dir=" + (dir / "farm")};
            if (i == 3) args.push_back("--quiet");
            shards.push_back(
                std::make_unique<ReelProcess>(args, dir / ("farm" + std::to_string(i) + ".out"),
                                              dir / ("farm" + std::to_string(i) + ".err")));
        }
        for (int i = 0; i < 4; ++i)
            EXPECT_EQ(shards[static_cast<std::size_t>(i)]->wait(), 0)
                << test::read_text(dir / ("farm" + std::to_string(i) + ".err"));
    }
    EXPECT_EQ(test::read_text(dir / "farm3.out"), "");  // --quiet
    EXPECT_NE(test::read_text(dir / "farm0.out").find("rendered 2 of 2 frames"), std::string::npos);

    for (const char* out : {"single", "farm"}) {
        const std::string frames = out == std::string("farm") ? "0-7" : "";
        std::vector<std::string> args = {"stats", "merge", dir / out};
        if (!frames.empty()) args.insert(args.end(), {"--frames", frames});
        ASSERT_EQ(test::run_reel(args, dir / "merge.out", dir / "merge.err"), 0)
            << test::read_text(dir / "merge.err");
        EXPECT_NE(test::read_text(dir / "merge.out")
                      .find("(8 frames) into " + (dir / out) + "/stats.csv"),
                  std::string::npos);
    }
    // A second merge does not replace the first.
    EXPECT_EQ(
        test::run_reel({"stats", "merge", dir / "farm"}, dir / "merge.out", dir / "merge.err"), 1);
    EXPECT_NE(test::read_text(dir / "merge.err").find("exists already; use --overwrite"),
              std::string::npos);

    for (int f = 0; f < kFrames; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.exr", f);
        const std::vector<float> a = pixels_of(dir / ("single/" + std::string(name)));
        ASSERT_FALSE(a.empty());
        EXPECT_EQ(a, pixels_of(dir / ("farm/" + std::string(name)))) << name;
    }
    const std::vector<std::string> single = rows_without_timings(dir / "single/stats.csv");
    EXPECT_EQ(single.size(), kFrames + 1u);
    EXPECT_EQ(single, rows_without_timings(dir / "farm/stats.csv"));
}

}  // namespace
}  // namespace reel
