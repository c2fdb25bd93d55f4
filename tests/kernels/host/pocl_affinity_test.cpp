// When reel asks PoCL to pin its workers (worker i on CPU i): only where every pinned CPU is
// one the process may use.

#include "kernels/host/pocl_affinity.h"

#include <gtest/gtest.h>

namespace reel {
namespace {

TEST(PoclAffinity, PinsWhenTheProcessMayUseEveryCpu) {
    EXPECT_TRUE(pocl_pinning_fits({0, 1}, 2, nullptr));
    EXPECT_TRUE(pocl_pinning_fits({0, 1, 2, 3}, 4, ""));
}

TEST(PoclAffinity, LeavesACpusetAlone) {
    EXPECT_FALSE(pocl_pinning_fits({4, 5, 6, 7}, 8, nullptr));  // a Slurm job step's cores
    EXPECT_FALSE(pocl_pinning_fits({0, 1}, 4, nullptr));        // workers 2 and 3 would fail
    EXPECT_FALSE(pocl_pinning_fits({}, 2, nullptr));
    EXPECT_FALSE(pocl_pinning_fits({0}, 0, nullptr));
}

TEST(PoclAffinity, CountsTheWorkersPoclWouldStart) {
    EXPECT_TRUE(pocl_pinning_fits({0, 1}, 4, "2"));         // two workers, on the two allowed CPUs
    EXPECT_FALSE(pocl_pinning_fits({0, 1, 2, 3}, 4, "8"));  // more workers than CPUs
    EXPECT_FALSE(pocl_pinning_fits({0, 1}, 2, "two"));
    EXPECT_FALSE(pocl_pinning_fits({0, 1}, 2, "0"));
}

}  // namespace
}  // namespace reel
