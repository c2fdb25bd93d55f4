// The frame loop end to end: builtin:demo through build, trace and the writer thread into EXR,
// PNG and CSV files; resume, overwrite protection and writer errors.

#include "renderer/batch/frame_loop.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "renderer/batch/exr_writer.h"
#include "renderer/batch/ray_estimate.h"
#include "renderer/batch/stats_csv.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Two frames of builtin:demo at 64x36, 1 spp; `sets` are --set overrides.
Job small_job(const ScratchDir& dir, const std::vector<std::string>& sets = {}) {
    return parse_job(
        "scene: builtin:demo\n"
        "frames: {start: 0, end: 1}\n"
        "image: {width: 64, height: 36, spp: 1}\n"
        "output: {dir: out, preview: true}\n",
        dir / "job.yaml", sets);
}

FrameLoopOptions quiet(bool overwrite = false, bool resume = false) {
    FrameLoopOptions o;
    o.quiet = true;
    o.overwrite = overwrite;
    o.resume = resume;
    return o;
}

std::vector<std::string> csv_lines(const std::string& path) {
    std::stringstream ss(test::read_text(path));
    std::vector<std::string> lines;
    for (std::string line; std::getline(ss, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> fields(const std::string& row) {
    std::stringstream ss(row);
    std::vector<std::string> out;
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
}

std::vector<float> pixels_of(const std::string& path, OIIO::ImageSpec* spec = nullptr) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    if (spec) *spec = in->spec();
    std::vector<float> px(static_cast<std::size_t>(in->spec().width) * in->spec().height * 4);
    EXPECT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

TEST(FrameLoop, RendersDemoFramesThenResumesOnlyWhatIsMissing) {
    ScratchDir dir;
    const Job job = small_job(dir);
    const FrameLoopSummary first = render_job(job, quiet());
    EXPECT_EQ(first.frames, 2);
    EXPECT_EQ(first.rendered, 2);
    EXPECT_EQ(first.skipped, 0);
    EXPECT_GT(first.mean_trace_ms, 0.0);
    EXPECT_NE(first.line().find("rendered 2 of 2 frames"), std::string::npos);

    const fs::path out = dir.path() / "out";
    EXPECT_EQ(dir.list(out),
              (std::vector<std::string>{"frame_0000.exr", "frame_0000.png", "frame_0001.exr",
                                        "frame_0001.png", "stats.csv",
                                        "stats.csv.lock"}));  // no temporary files
    OIIO::ImageSpec spec;
    const std::vector<float> frame1 = pixels_of((out / "frame_0001.exr").string(), &spec);
    EXPECT_EQ(spec.width, 64);
    EXPECT_EQ(spec.height, 36);
    EXPECT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(spec.get_int_attribute("reel:frame"), 1);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("reel:time_s"), 1.0f / 24.0f);
    EXPECT_EQ(spec.get_string_attribute("reel:job"), dir / "job.yaml");
    EXPECT_EQ(spec.get_string_attribute("reel:builder"), "gpu");
    EXPECT_EQ(spec.get_int_attribute("reel:bins"), 16);
    EXPECT_GT(spec.get_int_attribute("reel:triangles"), 10000);
    EXPECT_GT(spec.get_float_attribute("reel:sah_cost"), 0.0f);
    EXPECT_GE(spec.get_float_attribute("reel:trace_ms"), 0.0f);
    EXPECT_FALSE(spec.get_string_attribute("reel:version").empty());
    // A lit scene: finite, not all one colour, mostly covered by geometry (the ground).
    float lo = 1e30f, hi = -1e30f, alpha = 0;
    for (std::size_t i = 0; i < frame1.size(); ++i) {
        ASSERT_TRUE(std::isfinite(frame1[i]));
        if (i % 4 == 3)
            alpha += frame1[i];
        else
            lo = std::min(lo, frame1[i]), hi = std::max(hi, frame1[i]);
    }
    EXPECT_GT(hi - lo, 0.2f);
    EXPECT_GT(alpha / (64 * 36), 0.5f);

    const std::vector<std::string> rows = csv_lines((out / "stats.csv").string());
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0], stats_csv_header());
    const std::vector<std::string> f0 = fields(rows[1]);
    ASSERT_EQ(f0.size(), stats_csv_columns().size());
    EXPECT_EQ(f0[0], "0");
    EXPECT_EQ(f0[2], std::to_string(spec.get_int_attribute("reel:triangles")));
    EXPECT_GE(std::stoll(f0[6]), 64 * 36);  // rays: at least one primary ray per pixel
    EXPECT_GT(std::stod(f0[8]), 0.0);       // sah_cost
    EXPECT_GT(std::stoi(f0[9]), 1);         // nodes
    EXPECT_GT(std::stoi(f0[12]), 0);        // max_leaf_tris
    EXPECT_EQ(f0.back(), job.builder);      // builder
    EXPECT_EQ(fields(rows[2])[0], "1");

    // Without --overwrite or --resume, existing frames stop the render before it starts.
    EXPECT_THROW(render_job(job, quiet()), Error);

    // Resume re-renders only the missing frame, identically, and keeps the CSV whole.
    fs::remove(out / "frame_0001.exr");
    const FrameLoopSummary resumed = render_job(job, quiet(false, true));
    EXPECT_EQ(resumed.rendered, 1);
    EXPECT_EQ(resumed.skipped, 1);
    EXPECT_EQ(pixels_of((out / "frame_0001.exr").string()), frame1);
    const std::vector<std::string> after = csv_lines((out / "stats.csv").string());
    ASSERT_EQ(after.size(), 3u);
    EXPECT_EQ(after[1], rows[1]);
    EXPECT_EQ(fields(after[2])[0], "1");
}

TEST(FrameLoop, HostReferenceBuilderRendersTheSameImage) {
    ScratchDir dir;
    render_job(small_job(dir, {"frames={start: 5, end: 5}"}), quiet());
    const std::vector<float> a = pixels_of(dir / "out/frame_0005.exr");
    render_job(small_job(dir, {"frames={start: 5, end: 5}", "output.dir=" + (dir / "cpu"),
                               "bvh.builder=binned-cpu"}),
               quiet());
    // binned-cpu builds the same tree as the device builder, so the images agree closely.
    const std::vector<float> b = pixels_of(dir / "cpu/frame_0005.exr");
    ASSERT_EQ(a.size(), b.size());
    double err = 0;
    for (std::size_t i = 0; i < a.size(); ++i) err += std::abs(a[i] - b[i]);
    EXPECT_LT(err / a.size(), 1e-3);
}

// The builder column of each row of a stats.csv, in frame order.
std::vector<std::string> builder_column(const std::string& path) {
    std::vector<std::string> builders;
    const std::vector<std::string> rows = csv_lines(path);
    for (std::size_t i = 1; i < rows.size(); ++i) builders.push_back(fields(rows[i]).back());
    return builders;
}

TEST(FrameLoop, AutoBuilderNamesTheBuilderEachFrameUsedAndSurvivesResume) {
    ScratchDir dir;
    const Job job = small_job(dir, {"bvh.builder=auto", "frames={start: 0, end: 5}",
                                    "image={width: 32, height: 18, spp: 1}"});
    render_job(job, quiet());
    const fs::path out = dir.path() / "out";
    // The device builders take turns, in builder_names()' order, through a warm-up frame and
    // a measured frame each; the model chooses from there on, always a real builder.
    const std::vector<std::string> first = builder_column(out / "stats.csv");
    ASSERT_EQ(first.size(), 6u);
    EXPECT_EQ(std::vector<std::string>(first.begin(), first.begin() + 4),
              (std::vector<std::string>{"gpu", "lbvh", "gpu", "lbvh"}));
    for (const std::string& b : first) EXPECT_TRUE(b == "gpu" || b == "lbvh") << b;
    for (int f = 0; f < 6; ++f) {
        OIIO::ImageSpec spec;
        pixels_of(out / ("frame_000" + std::to_string(f) + ".exr"), &spec);
        EXPECT_EQ(spec.get_string_attribute("reel:builder"), first[f]) << f;
    }
    // The rays the tracer counted stay within the model's bound, and the camera rays are it.
    const std::unique_ptr<Sequence> sequence = open_job_sequence(job);
    const std::vector<std::string> rows = csv_lines(out / "stats.csv");
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::vector<std::string> row = fields(rows[i]);
        FrameScene scene = sequence->evaluate(std::stod(row[1]));
        scene.lights.insert(scene.lights.end(), job.lights.begin(), job.lights.end());
        const RayCounts bound = ray_bound(scene, job.render);
        EXPECT_EQ(std::stod(row[17]), bound.primary) << rows[i];  // primary_rays
        EXPECT_LE(std::stod(row[18]), bound.shadow) << rows[i];   // shadow_rays
        EXPECT_LE(std::stod(row[19]), bound.secondary) << rows[i];
        EXPECT_GT(std::stod(row[19]), 0.0) << rows[i];  // builtin:demo has a mirror and glass
    }

    // A resumed render: the rows of frames 3-5 lost (killed after their EXRs), frame 2 not
    // rendered. The restored rows keep their builders; frame 2, the resumed process's first
    // frame, is a warm-up frame of gpu.
    test::write_text(out / "stats.csv", rows[0] + "\n" + rows[1] + "\n" + rows[2] + "\n");
    fs::remove(out / "frame_0002.exr");
    const FrameLoopSummary resumed = render_job(job, quiet(false, true));
    EXPECT_EQ(resumed.rendered, 1);
    EXPECT_EQ(resumed.rows_restored, 3);
    EXPECT_EQ(builder_column(out / "stats.csv"),
              (std::vector<std::string>{first[0], first[1], "gpu", first[3], first[4], first[5]}));
}

TEST(FrameLoop, ExistingFramesAreNotOverwrittenAndNothingIsWritten) {
    ScratchDir dir;
    const Job job = small_job(dir);
    fs::create_directories(dir.path() / "out");
    test::write_text(dir / "out/frame_0001.exr", "not really an exr");
    try {
        render_job(job, quiet());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().path, dir / "out/frame_0001.exr");
        EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos);
    }
    EXPECT_EQ(test::read_text(dir / "out/frame_0001.exr"), "not really an exr");
    EXPECT_EQ(dir.list(dir.path() / "out"), std::vector<std::string>{"frame_0001.exr"});
}

TEST(FrameLoop, ResumeWithEverythingDoneTouchesNoDeviceAndKeepsValidRows) {
    ScratchDir dir;
    const Job job = small_job(dir);
    fs::create_directories(dir.path() / "out");
    FrameStats row;
    std::string csv = stats_csv_header() + "\n";
    for (const int f : {0, 1, 7}) {
        row.frame = f;
        csv += to_csv_row(row) + "\n";
    }
    test::write_text(dir / "out/stats.csv", csv);
    test::write_text(dir / "out/frame_0000.exr", "x");
    test::write_text(dir / "out/frame_0001.exr", "x");
    const FrameLoopSummary s = render_job(job, quiet(false, true));
    EXPECT_EQ(s.rendered, 0);
    EXPECT_EQ(s.skipped, 2);
    EXPECT_TRUE(s.device.empty());
    // Frame 7 has no EXR, so its row goes; 0 and 1 stay.
    const std::vector<std::string> rows = csv_lines(dir / "out/stats.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(fields(rows[1])[0], "0");
    EXPECT_EQ(fields(rows[2])[0], "1");
}

TEST(FrameLoop, WriterErrorsReachTheCaller) {
    ScratchDir dir;
    const Job job = small_job(dir, {"frames.end=0"});
    // A folder where the frame should go: the rename onto it fails on the writer thread.
    fs::create_directories(dir.path() / "out/frame_0000.exr/blocker");
    try {
        render_job(job, quiet(true));
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().path, dir / "out/frame_0000.exr");
    }
    EXPECT_EQ(dir.list(dir.path() / "out"),
              (std::vector<std::string>{"frame_0000.exr", "stats.csv", "stats.csv.lock"}));
}

TEST(FrameLoop, SceneErrorsPointAtTheJob) {
    ScratchDir dir;
    const Job job = parse_job("\nscene: builtin:demo:detail=nope\n", dir / "job.yaml");
    try {
        render_job(job, quiet());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 2);
        EXPECT_EQ(e.loc().key, "scene");
        EXPECT_NE(std::string(e.what()).find("bad value 'nope' for key 'detail'"),
                  std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir.path() / "out"));
    // The job's camera choice goes to the scene, which refuses what it does not have.
    const Job camera = parse_job("scene: builtin:demo\ncamera: {gltf: 1}\n", dir / "job.yaml");
    try {
        render_job(camera, quiet());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 1);
        EXPECT_NE(std::string(e.what()).find("has no camera 1"), std::string::npos);
    }
}

}  // namespace
}  // namespace reel

namespace reel {
namespace {

// The row a --resume gives back is the lost one with total_ms empty; a row an EXR stores in an
// older version's columns comes back in this version's.
TEST(FrameLoop, ResumeRestoresLostRowsAndPreviewsFromTheExrs) {
    ScratchDir dir;
    const Job job = small_job(dir);
    render_job(job, quiet());
    const fs::path out = dir.path() / "out";
    const std::vector<std::string> rows = csv_lines(out / "stats.csv");
    ASSERT_EQ(rows.size(), 3u);
    test::write_text(out / "stats.csv", rows[0] + "\n" + rows[1] + "\n");
    fs::remove(out / "frame_0001.png");
    const FrameLoopSummary s = render_job(job, quiet(false, true));
    EXPECT_EQ(s.rendered, 0);
    EXPECT_EQ(s.rows_restored, 1);
    EXPECT_EQ(s.previews_made, 1);
    EXPECT_TRUE(fs::exists(out / "frame_0001.png"));
    std::vector<std::string> lost = fields(rows[2]);
    lost[5] = "";  // total_ms
    std::string expected;
    for (const std::string& f : lost) expected += (expected.empty() ? "" : ",") + f;
    EXPECT_EQ(csv_lines(out / "stats.csv"), (std::vector<std::string>{rows[0], rows[1], expected}));

    // An EXR from a version with fewer columns.
    fs::remove(out / "frame_0001.exr");
    Image image{2, 2, std::vector<float>(16, 0.5f)};
    write_exr((out / "frame_0001.exr").string(), image,
              {{kStatsColumnsAttribute, std::string("frame,time_s,triangles")},
               {kStatsRowAttribute, std::string("1,0.04,99")}},
              {});
    test::write_text(out / "stats.csv", rows[0] + "\n" + rows[1] + "\n");
    render_job(job, quiet(false, true));
    EXPECT_EQ(csv_lines(out / "stats.csv").back(),
              migrate_csv_row("1,0.04,99", "frame,time_s,triangles"));
}

}  // namespace
}  // namespace reel
