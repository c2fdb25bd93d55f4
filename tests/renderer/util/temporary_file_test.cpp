// A file written under a temporary name and renamed into place, or removed when not committed.

#include "renderer/util/temporary_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

TEST(TemporaryFile, CommitRenamesIntoPlace) {
    ScratchDir dir;
    {
        TemporaryFile temp(dir / "movie.mp4");
        EXPECT_EQ(temp.path(), temporary_path(dir / "movie.mp4"));
        test::write_text(temp.path(), "new");
        dir.write("movie.mp4", "old");
        temp.commit();
    }
    EXPECT_EQ(dir.list(), std::vector<std::string>{"movie.mp4"});
    EXPECT_EQ(test::read_text(dir / "movie.mp4"), "new");
}

TEST(TemporaryFile, UncommittedFileIsRemovedAndTheOldOneKept) {
    ScratchDir dir;
    dir.write("movie.mp4", "old");
    {
        TemporaryFile temp(dir / "movie.mp4");
        test::write_text(temp.path(), "half written");
    }
    EXPECT_EQ(dir.list(), std::vector<std::string>{"movie.mp4"});
    EXPECT_EQ(test::read_text(dir / "movie.mp4"), "old");
}

TEST(TemporaryFile, FailedRenameNamesTheDestination) {
    ScratchDir dir;
    TemporaryFile temp(dir / "never-written.png");
    EXPECT_NE(test::error_text([&] {
                  temp.commit();
              }).find(dir / "never-written.png: cannot rename the finished file into place"),
              std::string::npos);
}

// A folder of its own from the template, gone with its contents at the end of the scope
// unless kept; a parent that does not exist is an error naming it.
TEST(TemporaryFolder, NewEachTimeRemovedUnlessKept) {
    ScratchDir dir;
    std::string removed, kept;
    {
        const TemporaryFolder a(dir / "stage-XXXXXX");
        TemporaryFolder b(dir / "stage-XXXXXX");
        removed = a.path();
        kept = b.path();
        EXPECT_NE(removed, kept);
        EXPECT_TRUE(std::filesystem::is_directory(removed));
        test::write_text(removed + "/frame.exr", "x");
        b.keep();
    }
    EXPECT_FALSE(std::filesystem::exists(removed));
    EXPECT_TRUE(std::filesystem::is_directory(kept));
    EXPECT_NE(test::error_text([&] {
                  TemporaryFolder(dir / "none/stage-XXXXXX");
              }).find(dir / "none: cannot create a folder there"),
              std::string::npos);
}

}  // namespace
}  // namespace reel
