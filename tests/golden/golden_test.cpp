// Golden-image tests (CTest label `golden`): every clip of golden_clips.h rendered through the
// frame loop and compared with its committed EXRs, each golden's middle frame checked against
// the double-precision reference tracer, and the image shown to be independent of the BVH
// builder. Frames, and a difference image for each failing frame, are left in
// <build>/tests/golden/out/<test>/<clip>/. The goldens are rewritten only by the
// golden-update target (golden_update.cpp), never by a test.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "bvh/builder.h"
#include "renderer/batch/exr_writer.h"
#include "renderer/batch/frame_loop.h"
#include "renderer/trace/reference_tracer.h"
#include "tests/golden/golden_clips.h"
#include "tests/golden/image_compare.h"

namespace reel::golden {

// gtest names the parameter of a failing test by its clip, not its bytes.
void PrintTo(const GoldenClip& clip, std::ostream* os) { *os << clip.name; }

namespace {

namespace fs = std::filesystem;

const std::string kGoldenRoot = std::string(REEL_SOURCE_DIR) + "/tests/golden";

// Different trees visit triangles in different orders, so a ray that hits two triangles at
// the same distance (a shared edge, a coplanar overlap) may take either one ("ties"); with
// shared vertex normals and one material per mesh the two give nearly the same colour, and a
// tie with different materials moves its pixel by one sample (1/spp <= 1/2 at the clips' spp).
// Measured on every clip with gpu, binned-cpu, sweep and embree: byte-identical images. So:
// at most 0.1% of the pixels off by more than 0.01, none by more than half a sample.
const CompareThresholds kBuilderTolerance = tolerance(0.01, 0.001, 0.5);

// REEL_GOLDEN_OUT in the environment moves the output, so that the run of these tests on
// another implementation (tests/opencl_impls) does not render into this one's folders.
fs::path out_root() {
    const char* moved = std::getenv("REEL_GOLDEN_OUT");
    return moved && *moved ? fs::path(moved) : fs::path(REEL_GOLDEN_OUT_DIR);
}

fs::path fresh_out_dir(const std::string& test, const GoldenClip& clip) {
    const fs::path dir = out_root() / test / clip.name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

FrameLoopOptions quiet() {
    FrameLoopOptions o;
    o.quiet = true;
    o.overwrite = true;
    return o;
}

std::string diff_path(const Job& job, int frame) {
    std::string p = frame_path(job, frame);
    return p.replace(p.size() - 4, 4, ".diff.png");
}

int middle_frame(const Job& job) {
    const std::vector<int> frames = golden_frames(job);
    return frames[frames.size() / 2];
}

class Golden : public ::testing::TestWithParam<GoldenClip> {};

TEST_P(Golden, MatchesCommittedImages) {
    const GoldenClip& clip = GetParam();
    const Job job = golden_job(clip, fresh_out_dir("matches_committed", clip).string());
    render_job(job, quiet());
    for (const int f : golden_frames(job)) {
        const std::string golden = golden_path(kGoldenRoot, clip, f);
        ASSERT_TRUE(fs::exists(golden))
            << golden << " is missing: render it with the golden-update target";
        const CompareOutcome c = compare(read_float_image(frame_path(job, f)),
                                         read_float_image(golden), clip.golden, diff_path(job, f));
        std::printf("[ %s ] frame %d vs golden: %s\n", clip.name.c_str(), f, c.summary.c_str());
        EXPECT_TRUE(c.same) << clip.name << " frame " << f << ": " << c.summary;
    }
}

// A golden is right, not only stable: it agrees with an independent tracer.
TEST_P(Golden, AgreesWithReferenceTracer) {
    const GoldenClip& clip = GetParam();
    const fs::path out = fresh_out_dir("agrees_with_reference", clip);
    const Job job = golden_job(clip, out.string());
    const int f = middle_frame(job);
    FrameScene scene = open_job_sequence(job)->evaluate(f / job.fps);
    scene.lights.insert(scene.lights.end(), job.lights.begin(), job.lights.end());
    const Image reference = render_reference(scene, resolve_camera(job, scene), job.render);
    const CompareOutcome c =
        compare(to_image_buf(reference), read_float_image(golden_path(kGoldenRoot, clip, f)),
                clip.reference, diff_path(job, f));
    std::printf("[ %s ] frame %d, reference vs golden: %s\n", clip.name.c_str(), f,
                c.summary.c_str());
    if (!c.same) write_exr(frame_path(job, f), reference, {}, ExrWriteOptions{false, true});
    EXPECT_TRUE(c.same) << clip.name << " frame " << f << ", reference vs golden: " << c.summary;
}

// The same frame with every builder's BVH: the tree must not change the picture.
TEST_P(Golden, DoesNotDependOnTheBuilder) {
    const GoldenClip& clip = GetParam();
    const fs::path out = fresh_out_dir("builder_independence", clip);
    const int f = middle_frame(golden_job(clip, out.string()));
    const std::vector<std::string> one_frame = {"frames.start=" + std::to_string(f),
                                                "frames.end=" + std::to_string(f)};
    auto render = [&](const std::string& builder) {
        const Job job = golden_job(clip, (out / builder).string(), builder, one_frame);
        render_job(job, quiet());
        return job;
    };
    const Job gpu = render("gpu");
    const OIIO::ImageBuf expected = read_float_image(frame_path(gpu, f));
    for (const std::string& builder : builder_names()) {
        if (builder == "gpu") continue;
        const Job job = render(builder);
        const CompareOutcome c = compare(read_float_image(frame_path(job, f)), expected,
                                         kBuilderTolerance, diff_path(job, f));
        std::printf("[ %s ] frame %d, %s vs gpu: %s\n", clip.name.c_str(), f, builder.c_str(),
                    c.summary.c_str());
        EXPECT_TRUE(c.same) << clip.name << " frame " << f << ", " << builder
                            << " vs gpu: " << c.summary;
    }
}

// The goldens show the animation: some pair of consecutive committed frames differs by more
// than the regression bar allows. A loader that stopped animating (an OBJ sequence stuck on one
// file, a glTF channel ignored) renders alike frames, and goldens regenerated from it would
// still pass MatchesCommittedImages; this fails instead. It also shows that the bar can tell
// the clip's frames apart. Only some pairs: STEP keys and a camera that reframes a growing
// mesh (explode) legitimately repeat a picture.
TEST_P(Golden, CommittedFramesShowTheAnimation) {
    const GoldenClip& clip = GetParam();
    const std::vector<int> frames =
        golden_frames(golden_job(clip, fresh_out_dir("committed_frames", clip).string()));
    ASSERT_GE(frames.size(), 2u) << clip.name;
    int differing = 0;
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
        const CompareOutcome c =
            compare(read_float_image(golden_path(kGoldenRoot, clip, frames[i + 1])),
                    read_float_image(golden_path(kGoldenRoot, clip, frames[i])), clip.golden);
        std::printf("[ %s ] golden frame %d vs %d: %s\n", clip.name.c_str(), frames[i + 1],
                    frames[i], c.summary.c_str());
        differing += !c.same;
    }
    EXPECT_GT(differing, 0) << clip.name << ": all " << frames.size()
                            << " committed frames look alike; does the clip still animate?";
}

INSTANTIATE_TEST_SUITE_P(Clips, Golden, ::testing::ValuesIn(golden_clips()),
                         [](const ::testing::TestParamInfo<GoldenClip>& info) {
                             return info.param.name;
                         });

}  // namespace
}  // namespace reel::golden
