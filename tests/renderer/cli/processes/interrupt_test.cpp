// Ctrl-C and SIGTERM sent to `reel render` running as a child process (the handler itself is
// tested in process by tests/renderer/batch/interrupt_test.cpp).

#include "renderer/batch/interrupt.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <regex>
#include <sstream>
#include <thread>

#include "renderer/batch/stats_csv.h"
#include "tests/support/demo_job.h"
#include "tests/support/reel_process.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::csv_frames;
using test::ReelProcess;
using test::ScratchDir;

// Enough frames that the render cannot finish between its first frame and the signal.
void write_job(const ScratchDir& dir, int frames) {
    test::write_text(dir / "job.yaml", test::demo_job_yaml(frames, 64, 36, 2));
}

bool wait_for(const std::string& path, std::chrono::seconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (!fs::exists(path)) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

std::vector<int> exr_frames(const fs::path& folder) {
    std::vector<int> frames;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "temporary file left: " << name;
        if (e.path().extension() == ".exr") frames.push_back(std::stoi(name.substr(6, 4)));
    }
    std::sort(frames.begin(), frames.end());
    return frames;
}

std::vector<float> pixels_of(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in) return {};
    std::vector<float> px(static_cast<std::size_t>(in->spec().width) * in->spec().height * 4);
    EXPECT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

// Sends `signal_number` after the first frame is on disk; checks what a user relies on. With
// `compare`, the interrupted and resumed frames must equal those of an uninterrupted render.
void interrupt_after_first_frame(int signal_number, int expected_exit, bool compare) {
    ScratchDir dir;
    constexpr int kFrames = 40;
    write_job(dir, kFrames);
    const std::string job = dir / "job.yaml";
    {
        ReelProcess reel({"render", job, "--set", "render.max_depth=4"}, dir / "stdout.txt",
                         dir / "stderr.txt");
        ASSERT_TRUE(wait_for(dir / "out/frame_0000.exr", std::chrono::seconds(120)));
        reel.signal(signal_number);
        EXPECT_EQ(reel.wait(), expected_exit);
    }
    const std::string err = test::read_text(dir / "stderr.txt");
    const std::vector<int> on_disk = exr_frames(dir.path() / "out");
    ASSERT_FALSE(on_disk.empty());
    EXPECT_LT(on_disk.size(), static_cast<std::size_t>(kFrames)) << "finished before the signal";
    // The CSV lists exactly the frames on disk.
    EXPECT_EQ(csv_frames(dir / "out/stats.csv"), on_disk);
    EXPECT_TRUE(std::regex_search(
        err, std::regex(std::string("interrupted by ") + signal_name(signal_number) +
                        ": \\d+ of 40 frames rendered now, \\d+ left")))
        << err;
    const std::string resume = std::string("resume with: ") + REEL_BINARY + " render " + job +
                               " --set render.max_depth=4 --resume\n";
    EXPECT_NE(err.find(resume), std::string::npos) << err;

    // The printed command finishes the job; the CSV then lists every frame once, in order.
    EXPECT_EQ(test::run_reel({"render", job, "--set", "render.max_depth=4", "--resume", "--quiet"},
                             dir / "stdout2.txt", dir / "stderr2.txt"),
              0)
        << test::read_text(dir / "stderr2.txt");
    std::vector<int> all(kFrames);
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(exr_frames(dir.path() / "out"), all);
    EXPECT_EQ(csv_frames(dir / "out/stats.csv"), all);
    if (!compare) return;
    ASSERT_EQ(test::run_reel({"render", job, "--set", "render.max_depth=4", "--set",
                              "output.dir=" + (dir / "whole"), "--quiet"},
                             dir / "stdout3.txt", dir / "stderr3.txt"),
              0);
    for (int f = 0; f < kFrames; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.exr", f);
        EXPECT_EQ(pixels_of(dir / ("out/" + std::string(name))),
                  pixels_of(dir / ("whole/" + std::string(name))))
            << name;
    }
}

TEST(InterruptedRender, SigintFinishesTheFrameInFlightAndPrintsTheResumeCommand) {
    interrupt_after_first_frame(SIGINT, 130, false);
}

TEST(InterruptedRender, SigtermThenResumeEqualsAnUninterruptedRender) {
    interrupt_after_first_frame(SIGTERM, 143, true);
}

}  // namespace
}  // namespace reel
