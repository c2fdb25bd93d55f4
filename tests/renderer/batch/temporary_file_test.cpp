// A file written under a temporary name and renamed into place, or removed when not committed.

#include "renderer/batch/temporary_file.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace reel
