// Frame claims and the locks under them: one holder at a time, free again when the holder is
// done or dead; and REEL_FAULT's parsing, which must refuse what it cannot honour.

#include "renderer/batch/frame_claim.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/fault_point.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

TEST(FrameClaim, OneHolderAtATimeAndTheFileGoesWithTheClaim) {
    ScratchDir dir;
    const std::string exr = dir / "frame_0003.exr";
    {
        std::optional<FrameClaim> first = FrameClaim::try_take(exr);
        ASSERT_TRUE(first);
        EXPECT_TRUE(frame_is_claimed(exr));
        std::string holder;
        EXPECT_FALSE(FrameClaim::try_take(exr, &holder));  // another open file: refused
        EXPECT_EQ(holder.rfind("process " + std::to_string(::getpid()) + " on ", 0), 0u) << holder;
    }
    EXPECT_FALSE(fs::exists(claim_path(exr)));
    EXPECT_FALSE(frame_is_claimed(exr));
    EXPECT_TRUE(FrameClaim::try_take(exr));
}

TEST(FrameClaim, ADeadHoldersClaimIsFree) {
    ScratchDir dir;
    const std::string exr = dir / "frame_0000.exr";
    const pid_t child = ::fork();
    if (child == 0) {
        // Take the claim and die without releasing it, as a killed render does.
        std::optional<FrameClaim> claim = FrameClaim::try_take(exr);
        ::_exit(claim ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_TRUE(fs::exists(claim_path(exr)));  // the file stays ...
    EXPECT_FALSE(frame_is_claimed(exr));       // ... but its lock died with its holder
    EXPECT_TRUE(FrameClaim::try_take(exr));
}

TEST(FaultPoint, ParsesActionPointAndFrameAndRefusesTheRest) {
    {
        const test::ScopedEnv env("REEL_FAULT", "stop:exr-temporary:12");
        const std::optional<FaultPoint> f = fault_point_from_environment();
        ASSERT_TRUE(f);
        EXPECT_EQ(f->action, FaultPoint::Action::stop);
        EXPECT_EQ(f->point, "exr-temporary");
        EXPECT_EQ(f->frame, 12);
        f->reach("exr", 12);            // another point: nothing happens
        f->reach("exr-temporary", 11);  // another frame: nothing happens
    }
    for (const char* bad :
         {"kill:exr", "explode:exr:1", "kill:nowhere:1", "kill:exr:x", "kill:exr:-1"}) {
        const test::ScopedEnv env("REEL_FAULT", bad);
        try {
            fault_point_from_environment();
            FAIL() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string("REEL_FAULT=") + bad + ": ", 0), 0u)
                << e.what();
        }
    }
    const test::ScopedEnv unset("REEL_FAULT", "");
    EXPECT_FALSE(fault_point_from_environment());
}

}  // namespace
}  // namespace reel
