#include "sequences/frame_pattern.h"

#include <gtest/gtest.h>

#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

// The message FramePattern::parse() rejects `pattern` with.
std::string pattern_error(const std::string& pattern) {
    return test::error_text([&] { FramePattern::parse(pattern); });
}

TEST(FramePattern, PrintfFieldsExpandAsPrintfDoes) {
    EXPECT_EQ(FramePattern::parse("seq/frame_%04d.obj").path(7), "seq/frame_0007.obj");
    EXPECT_EQ(FramePattern::parse("seq/frame_%04d.obj").path(12345), "seq/frame_12345.obj");
    EXPECT_EQ(FramePattern::parse("f%d.obj").path(0), "f0.obj");
    EXPECT_EQ(FramePattern::parse("f%d.obj").path(42), "f42.obj");
    EXPECT_EQ(FramePattern::parse("/abs/100%%_%03d.obj").path(5), "/abs/100%_005.obj");
}

TEST(FramePattern, HashRunsAreZeroPaddedToTheirLength) {
    EXPECT_EQ(FramePattern::parse("seq/frame_####.obj").path(7), "seq/frame_0007.obj");
    EXPECT_EQ(FramePattern::parse("seq/f#.obj").path(31), "seq/f31.obj");
    EXPECT_EQ(FramePattern::parse("a.b/##_x.obj").path(3), "a.b/03_x.obj");
}

TEST(FramePattern, BadPatternsAreErrorsNamingThePattern) {
    for (const std::string bad :
         {"seq/frame.obj", "seq/frame_%s.obj", "seq/frame_%x.obj", "seq/f_%d_%d.obj",
          "seq/f_####_%d.obj", "seq/f_##_##.obj", "seq%d/f_%d.obj", "seq#/f_##.obj",
          "seq/f_%5d.obj", "seq/f_%012d.obj", "seq/f_##########.obj", "seq/f_%d1.obj", "seq/f_%"}) {
        const std::string e = pattern_error(bad);
        EXPECT_EQ(e.rfind(bad + ": bad frame pattern: ", 0), 0u) << bad << " -> " << e;
    }
    EXPECT_NE(pattern_error("seq/f_%5d.obj").find("use %05d"), std::string::npos);
    EXPECT_NE(pattern_error("seq/f_%d_%d.obj").find("more than one"), std::string::npos);
}

TEST(FramePattern, LooksLikePatternOnlyByTheFileName) {
    EXPECT_TRUE(FramePattern::looks_like_pattern("seq/f_%04d.obj"));
    EXPECT_TRUE(FramePattern::looks_like_pattern("seq/f_##.obj"));
    EXPECT_FALSE(FramePattern::looks_like_pattern("se#q/f.obj"));
    EXPECT_FALSE(FramePattern::looks_like_pattern("seq/f.obj"));
}

TEST(FramePattern, ScanFindsExactlyTheNamesThePatternWrites) {
    test::ScratchDir dir;
    for (const char* name : {"f_0003.obj", "f_0001.obj", "f_12345.obj", "f_07.obj", "f_0002.OBJ",
                             "f_0004.obj.bak", "g_0005.obj", "f_abcd.obj"})
        dir.write(name, "");
    std::filesystem::create_directories(dir.path() / "f_0009.obj");  // a folder, not a file
    const std::string folder = dir.path().string();
    EXPECT_EQ(FramePattern::parse(folder + "/f_%04d.obj").scan(),
              (std::vector<long long>{1, 3, 12345}));
    EXPECT_EQ(FramePattern::parse(folder + "/f_####.obj").scan(),
              (std::vector<long long>{1, 3, 12345}));
    EXPECT_EQ(FramePattern::parse(folder + "/f_%d.obj").scan(), (std::vector<long long>{12345}));
    EXPECT_TRUE(FramePattern::parse(folder + "/nothing/f_%d.obj").scan().empty());
}

}  // namespace
}  // namespace reel
