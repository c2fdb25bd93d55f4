// Renders that die, or run side by side, on one output folder, as on a farm: `reel render
// --resume` killed (REEL_FAULT, renderer/batch/fault_point.h) at each point of a frame's output
// and resumed; two and four concurrent --resume renders of one job; and a live render on
// another host (a UTS namespace of its own, as root) whose claim and temporary must be left
// alone. Each ends with every frame's EXR, preview and stats.csv row exactly once.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "renderer/batch/stats_csv.h"
#include "tests/support/demo_job.h"
#include "tests/support/reel_process.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ReelProcess;
using test::ScopedEnv;
using test::ScratchDir;

constexpr int kFrames = 48;

std::string write_job(const ScratchDir& dir, const std::string& output_extra = "") {
    std::string yaml = test::demo_job_yaml(kFrames, 48, 27, 1);
    yaml.replace(yaml.find("output: {dir: out}"), 18,
                 "output: {dir: out, preview: true" + output_extra + "}");
    test::write_text(dir / "job.yaml", yaml);
    return dir / "job.yaml";
}

std::vector<int> all_frames() {
    std::vector<int> all(kFrames);
    std::iota(all.begin(), all.end(), 0);
    return all;
}

// The frames of a folder's EXRs and previews, and every file that should not be there after a
// render: temporaries and claims.
struct FolderState {
    std::vector<int> exrs, previews;
    std::vector<std::string> leftovers;
};

FolderState state_of(const fs::path& folder) {
    FolderState s;
    const std::set<std::string> expected = {"stats.csv", "stats.csv.lock", "movie.lock",
                                            "movie.mp4"};
    std::set<int> exrs, previews;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string name = e.path().filename().string();
        if (std::regex_match(name, std::regex("frame_\\d{4}\\.exr")))
            exrs.insert(std::stoi(name.substr(6, 4)));
        else if (std::regex_match(name, std::regex("frame_\\d{4}\\.png")))
            previews.insert(std::stoi(name.substr(6, 4)));
        else if (!expected.count(name))
            s.leftovers.push_back(name);
    }
    s.exrs.assign(exrs.begin(), exrs.end());
    s.previews.assign(previews.begin(), previews.end());
    return s;
}

// The CSV's rows with the timing columns, which differ between runs, blanked.
std::vector<std::string> rows_without_timings(const std::string& path) {
    const std::vector<std::string>& columns = stats_csv_columns();
    std::stringstream ss(test::read_text(path));
    std::vector<std::string> rows;
    for (std::string line; std::getline(ss, line);) {
        std::stringstream fields(line);
        std::string row, field;
        for (std::size_t i = 0; std::getline(fields, field, ','); ++i) {
            const std::string& c = i < columns.size() ? columns[i] : std::string();
            const bool timing =
                c == "mrays_per_s" || (c.size() > 3 && c.substr(c.size() - 3) == "_ms");
            row += (i ? "," : "") + (timing ? std::string("*") : field);
        }
        rows.push_back(row);
    }
    return rows;
}

// The pixels of an EXR (RGBA) or a PNG preview (RGB), as floats.
std::vector<float> pixels_of(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in) return {};
    const int channels = in->spec().nchannels;
    std::vector<float> px(static_cast<std::size_t>(in->spec().width) * in->spec().height *
                          channels);
    EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

std::string frame_name(int f, const char* extension) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.%s", f, extension);
    return name;
}

// The frames a render's log says it rendered ("frame N [i/n] ..." lines).
std::vector<int> logged_frames(const std::string& log) {
    std::vector<int> frames;
    static const std::regex line("(^|\n)frame (\\d+) \\[");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator();
         ++it)
        frames.push_back(std::stoi((*it)[2]));
    return frames;
}

// Checks what every finished render of the job must leave, against an uninterrupted render.
void expect_complete(const fs::path& out, const fs::path& whole) {
    const FolderState s = state_of(out);
    EXPECT_EQ(s.exrs, all_frames());
    EXPECT_EQ(s.previews, all_frames());
    EXPECT_EQ(s.leftovers, std::vector<std::string>{});
    EXPECT_EQ(test::csv_frames(out / "stats.csv"), all_frames());
    EXPECT_EQ(rows_without_timings(out / "stats.csv"), rows_without_timings(whole / "stats.csv"));
    // Previews made again from an EXR equal those written with it.
    for (int f = 0; f < kFrames; ++f)
        for (const char* extension : {"exr", "png"})
            EXPECT_EQ(pixels_of(out / frame_name(f, extension)),
                      pixels_of(whole / frame_name(f, extension)))
                << frame_name(f, extension);
}

// One uninterrupted render of the job, the reference.
fs::path render_whole(const ScratchDir& dir, const std::string& job) {
    EXPECT_EQ(test::run_reel({"render", job, "--set", "output.dir=" + (dir / "whole"), "--quiet"},
                             dir / "whole.out", dir / "whole.err"),
              0)
        << test::read_text(dir / "whole.err");
    return dir.path() / "whole";
}

TEST(KilledRender, ResumeCompletesTheFrameWhereverTheKillCame) {
    ScratchDir dir;
    const std::string job = write_job(dir);
    const fs::path whole = render_whole(dir, job);
    for (const std::string point : {"exr-temporary", "exr", "preview", "row"}) {
        SCOPED_TRACE(point);
        const std::string out = dir / ("out-" + point);
        {
            const ScopedEnv fault("REEL_FAULT", "kill:" + point + ":21");
            EXPECT_EQ(test::run_reel({"render", job, "--set", "output.dir=" + out, "--quiet"},
                                     dir / "killed.out", dir / "killed.err"),
                      1000 + SIGKILL)
                << test::read_text(dir / "killed.err");
        }
        const FolderState killed = state_of(out);
        EXPECT_EQ(killed.exrs.size(), point == "exr-temporary" ? 21u : 22u);
        EXPECT_EQ(killed.previews.size(), point == "exr-temporary" || point == "exr" ? 21u : 22u);
        ASSERT_EQ(test::run_reel({"render", job, "--set", "output.dir=" + out, "--resume"},
                                 dir / "resumed.out", dir / "resumed.err"),
                  0)
            << test::read_text(dir / "resumed.err");
        const std::string log = test::read_text(dir / "resumed.out");
        if (point == "exr" || point == "preview") {
            EXPECT_NE(log.find("finished frames completed from their EXRs: 1 stats.csv rows "
                               "(frames 21)"),
                      std::string::npos)
                << log;
        }
        if (point == "exr") {
            EXPECT_NE(log.find("1 previews (frames 21)"), std::string::npos) << log;
        }
        expect_complete(out, whole);
    }
}

// `processes` concurrent `reel render --resume` of the job into one folder.
void render_concurrently(int processes, const std::string& output_extra) {
    ScratchDir dir;
    const std::string job = write_job(dir, output_extra);
    const fs::path whole = render_whole(dir, job);
    std::vector<std::unique_ptr<ReelProcess>> renders;
    for (int i = 0; i < processes; ++i)
        renders.push_back(std::make_unique<ReelProcess>(
            std::vector<std::string>{"render", job, "--resume"},
            dir / ("r" + std::to_string(i) + ".out"), dir / ("r" + std::to_string(i) + ".err")));
    // stats.csv read while they run: never a duplicate row, never a row that does not parse,
    // never fewer rows than before.
    std::size_t reads = 0, most = 0;
    const auto all_ended = [&] {
        bool ended = true;
        for (auto& r : renders) ended = r->ended() && ended;
        return ended;
    };
    while (!all_ended()) {
        if (fs::exists(dir / "out/stats.csv")) {
            const std::vector<int> rows = test::csv_frames(dir / "out/stats.csv");
            EXPECT_EQ(std::set<int>(rows.begin(), rows.end()).size(), rows.size());
            EXPECT_GE(rows.size(), most);
            most = std::max(most, rows.size());
            ++reads;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_GT(reads, 0u);
    std::vector<int> logged;
    int movies = 0;
    for (int i = 0; i < processes; ++i) {
        EXPECT_EQ(renders[static_cast<std::size_t>(i)]->wait(), 0)
            << test::read_text(dir / ("r" + std::to_string(i) + ".err"));
        const std::string log = test::read_text(dir / ("r" + std::to_string(i) + ".out"));
        const std::vector<int> mine = logged_frames(log);
        logged.insert(logged.end(), mine.begin(), mine.end());
        movies += log.find("wrote " + (dir / "out/movie.mp4")) != std::string::npos;
    }
    std::sort(logged.begin(), logged.end());
    EXPECT_EQ(logged, all_frames());  // each frame rendered by exactly one process
    if (!output_extra.empty()) {
        EXPECT_EQ(movies, 1);
    }
    expect_complete(dir.path() / "out", whole);
}

TEST(SharedFolder, TwoConcurrentResumesRenderEachFrameOnce) { render_concurrently(2, ""); }

TEST(SharedFolder, AFrameClaimedByALiveRenderIsLeftToIt) {
    // Deterministic overlap: the first render stops itself holding frame 0's claim; the second
    // renders the other frames, then the first goes on beside it.
    ScratchDir dir;
    const std::string job = write_job(dir);
    const fs::path whole = render_whole(dir, job);
    std::unique_ptr<ReelProcess> first;
    {
        const ScopedEnv fault("REEL_FAULT", "stop:claimed:0");
        first = std::make_unique<ReelProcess>(std::vector<std::string>{"render", job, "--resume"},
                                              dir / "first.out", dir / "first.err");
    }
    ASSERT_TRUE(first->wait_until_stopped()) << test::read_text(dir / "first.err");
    ReelProcess second({"render", job, "--resume"}, dir / "second.out", dir / "second.err");
    while (!fs::exists(dir / "out/frame_0005.exr") && !second.ended())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    first->signal(SIGCONT);
    EXPECT_EQ(first->wait(), 0) << test::read_text(dir / "first.err");
    EXPECT_EQ(second.wait(), 0) << test::read_text(dir / "second.err");
    const std::vector<int> mine = logged_frames(test::read_text(dir / "first.out"));
    const std::vector<int> theirs = logged_frames(test::read_text(dir / "second.out"));
    ASSERT_FALSE(mine.empty());
    EXPECT_EQ(mine.front(), 0);
    EXPECT_EQ(std::count(theirs.begin(), theirs.end(), 0), 0);
    EXPECT_TRUE(
        std::regex_search(test::read_text(dir / "second.out"),
                          std::regex("\\(\\d+ skipped, [1-9]\\d* taken by other processes\\)")))
        << test::read_text(dir / "second.out");
    std::vector<int> logged = mine;
    logged.insert(logged.end(), theirs.begin(), theirs.end());
    std::sort(logged.begin(), logged.end());
    EXPECT_EQ(logged, all_frames());
    expect_complete(dir.path() / "out", whole);
}

TEST(SharedFolder, FourConcurrentResumesRenderEachFrameOnceAndOneMakesTheMovie) {
    render_concurrently(4, ", movie: {contact_sheet: false}");
}

TEST(SharedFolder, ALiveRenderOnAnotherHostKeepsItsClaimAndTemporary) {
    if (::geteuid() != 0) {
        if (std::getenv("CI")) FAIL() << "CI must run this test as root (unshare --uts)";
        GTEST_SKIP() << "needs root: another host name comes from unshare --uts";
    }
    ScratchDir dir;
    const std::string job = write_job(dir);
    const fs::path whole = render_whole(dir, job);
    // The other host's render stops itself with frame 0's EXR written under its temporary
    // name, holding the frame's claim (and perhaps the next one's, rendered meanwhile).
    std::unique_ptr<ReelProcess> other;
    {
        const ScopedEnv fault("REEL_FAULT", "stop:exr-temporary:0");
        other = std::make_unique<ReelProcess>(
            std::vector<std::string>{"render", job, "--resume"}, dir / "other.out",
            dir / "other.err",
            std::vector<std::string>{"unshare", "--uts", "sh", "-c",
                                     "hostname otherhost && exec \"$0\" \"$@\""});
    }
    ASSERT_TRUE(other->wait_until_stopped()) << test::read_text(dir / "other.err");
    const std::string temporary =
        dir / ("out/frame_0000.exr.tmp-otherhost-" + std::to_string(other->pid()));
    ASSERT_TRUE(fs::exists(temporary));

    ASSERT_EQ(test::run_reel({"render", job, "--resume"}, dir / "here.out", dir / "here.err"), 0)
        << test::read_text(dir / "here.err");
    EXPECT_NE(test::read_text(dir / "here.err")
                  .find(temporary + ": left alone, written by process " +
                        std::to_string(other->pid()) + " on otherhost"),
              std::string::npos)
        << test::read_text(dir / "here.err");
    std::smatch m;
    const std::string here = test::read_text(dir / "here.out");
    ASSERT_TRUE(std::regex_search(
        here, m,
        std::regex("rendered (\\d+) of 48 frames \\(0 skipped, (\\d+) taken by other "
                   "processes\\)")))
        << here;
    EXPECT_EQ(std::stoi(m[1]) + std::stoi(m[2]), kFrames);
    EXPECT_GE(std::stoi(m[2]), 1);
    EXPECT_TRUE(fs::exists(temporary));
    EXPECT_FALSE(fs::exists(dir / "out/frame_0000.exr"));

    other->signal(SIGCONT);
    EXPECT_EQ(other->wait(), 0) << test::read_text(dir / "other.err");
    std::vector<int> logged = logged_frames(here);
    const std::vector<int> theirs = logged_frames(test::read_text(dir / "other.out"));
    EXPECT_EQ(static_cast<int>(theirs.size()), std::stoi(m[2]));
    logged.insert(logged.end(), theirs.begin(), theirs.end());
    std::sort(logged.begin(), logged.end());
    EXPECT_EQ(logged, all_frames());
    expect_complete(dir.path() / "out", whole);
}

}  // namespace
}  // namespace reel

namespace reel {
namespace {

TEST(SharedFolder, ADeadHostsTemporaryGoesWithTheClaimItWasWrittenUnder) {
    ScratchDir dir;
    const std::string job = write_job(dir);
    std::filesystem::create_directories(dir.path() / "out");
    const std::string temporary = dir / "out/frame_0003.exr.tmp-deadhost-123";
    test::write_text(temporary, "half an EXR");
    ASSERT_EQ(test::run_reel({"render", job, "--resume", "--frames", "0-5"}, dir / "r.out",
                             dir / "r.err"),
              0)
        << test::read_text(dir / "r.err");
    EXPECT_FALSE(fs::exists(temporary));
    const std::string err = test::read_text(dir / "r.err");
    EXPECT_NE(err.find(temporary + ": left alone, written by process 123 on deadhost"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(temporary + ": removed, its writer on another host held the frame's "
                                   "claim, which is free now"),
              std::string::npos)
        << err;
}

}  // namespace
}  // namespace reel
