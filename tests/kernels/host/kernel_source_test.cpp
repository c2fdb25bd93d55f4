#include "kernels/host/kernel_source.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// Points REEL_KERNEL_DIR at a scratch folder for the lifetime of the object.
class ScratchKernelDir {
  public:
    ScratchKernelDir() {
        dir_ =
            fs::temp_directory_path() /
            ("reel-kernels-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_ / "sub");
        setenv("REEL_KERNEL_DIR", dir_.c_str(), 1);
    }
    ~ScratchKernelDir() {
        unsetenv("REEL_KERNEL_DIR");
        fs::remove_all(dir_);
    }
    void write(const std::string& path, const std::string& text) const {
        std::ofstream(dir_ / path) << text;
    }

  private:
    fs::path dir_;
};

TEST(KernelSource, EmbeddedFilesAreFound) {
    const std::string text = read_kernel_file("shared/bvh_node.h");
    EXPECT_NE(text.find("typedef struct BvhNode"), std::string::npos);
}

TEST(KernelSource, UnknownFileIsAnError) {
    EXPECT_THROW(read_kernel_file("no/such/file.cl"), Error);
}

TEST(KernelSource, IncludesExpandWithLineMarkers) {
    const std::string text = expand_kernel_source("build/gpu_builder.cl");
    EXPECT_NE(text.find("#line 1 \"shared/aabb.h\""), std::string::npos);
    EXPECT_NE(text.find("#line 1 \"shared/cl_compat.h\""), std::string::npos);
    EXPECT_EQ(text.find("#include \""), std::string::npos);  // <...> stays: host-only branches
}

TEST(KernelSource, KernelDirOverridesEmbeddedTable) {
    ScratchKernelDir dir;
    dir.write("sub/a.cl", "#include \"b.h\"\nkernel_a\n");
    dir.write("sub/b.h", "header_b\n");
    const std::string text = expand_kernel_source("sub/a.cl");
    EXPECT_NE(text.find("header_b"), std::string::npos);
    EXPECT_NE(text.find("#line 2 \"sub/a.cl\""), std::string::npos);
}

TEST(KernelSource, MissingIncludeNamesIncluder) {
    ScratchKernelDir dir;
    dir.write("sub/a.cl", "#include \"missing.h\"\n");
    const std::string e = test::error_text([] { expand_kernel_source("sub/a.cl"); });
    EXPECT_NE(e.find("sub/a.cl"), std::string::npos);
    EXPECT_NE(e.find("missing.h"), std::string::npos);
}

TEST(KernelSource, IncludeCycleStops) {
    ScratchKernelDir dir;
    dir.write("sub/a.cl", "#include \"a.cl\"\n");
    EXPECT_THROW(expand_kernel_source("sub/a.cl"), Error);
}

}  // namespace
}  // namespace reel
