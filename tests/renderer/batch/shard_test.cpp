#include "renderer/batch/shard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

std::vector<int> frames_from(int start, int end, int step) {
    std::vector<int> f;
    for (int i = start; i <= end; i += step) f.push_back(i);
    return f;
}

TEST(Shard, ParsesZeroBasedIndexOverCount) {
    const Shard s = parse_shard("2/8", ShardMode::blocks);
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 8);
    EXPECT_EQ(s.mode, ShardMode::blocks);
    EXPECT_EQ(parse_shard("0/1").mode, ShardMode::round_robin);
}

TEST(Shard, RejectsMalformedAndOutOfRangeShards) {
    for (const char* bad : {"", "1", "1/", "/4", "a/4", "-1/4", "1/4/2", "4/4", "0/0"}) {
        try {
            parse_shard(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const Error& e) {
            EXPECT_EQ(e.loc().path, "--shard") << bad;
        }
    }
    const std::string e = test::error_text([] { parse_shard("4/4"); });
    EXPECT_NE(e.find("0-based"), std::string::npos) << e;
    EXPECT_THROW(parse_shard_mode("stripes"), Error);
    EXPECT_EQ(parse_shard_mode("blocks"), ShardMode::blocks);
    EXPECT_STREQ(shard_mode_name(ShardMode::round_robin), "round-robin");
}

TEST(Shard, RoundRobinTakesEveryNthPositionOfTheList) {
    const std::vector<int> frames = frames_from(10, 28, 2);  // 10 frames: 10, 12, ..., 28
    EXPECT_EQ(shard_frames(frames, Shard{1, 4}), (std::vector<int>{12, 20, 28}));
    EXPECT_EQ(shard_frames(frames, Shard{3, 4}), (std::vector<int>{16, 24}));
}

TEST(Shard, BlocksAreContiguousAndDifferByAtMostOne) {
    const std::vector<int> frames = frames_from(0, 9, 1);
    const ShardMode b = ShardMode::blocks;
    EXPECT_EQ(shard_frames(frames, Shard{0, 4, b}), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(shard_frames(frames, Shard{1, 4, b}), (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(shard_frames(frames, Shard{2, 4, b}), (std::vector<int>{6, 7}));
    EXPECT_EQ(shard_frames(frames, Shard{3, 4, b}), (std::vector<int>{8, 9}));
}

TEST(Shard, EveryFrameIsInExactlyOneShardInBothModes) {
    for (const ShardMode mode : {ShardMode::round_robin, ShardMode::blocks})
        for (const int n_frames : {0, 1, 5, 48})
            for (const int count : {1, 2, 3, 7, 48, 60}) {
                const std::vector<int> frames = frames_from(3, 3 + 2 * (n_frames - 1), 2);
                std::vector<int> all;
                for (int i = 0; i < count; ++i) {
                    const std::vector<int> s = shard_frames(frames, Shard{i, count, mode});
                    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
                    all.insert(all.end(), s.begin(), s.end());
                }
                std::sort(all.begin(), all.end());
                EXPECT_EQ(all, frames) << shard_mode_name(mode) << " " << n_frames << "/" << count;
            }
}

TEST(Shard, StatsNameTagsTheFileBeforeItsExtension) {
    EXPECT_EQ(shard_stats_name("stats.csv", Shard{2, 8}), "stats.shard-2-of-8.csv");
    EXPECT_EQ(shard_stats_name("logs/run.csv", Shard{0, 1}), "logs/run.shard-0-of-1.csv");
    EXPECT_EQ(shard_stats_name("stats", Shard{1, 2}), "stats.shard-1-of-2");
}

}  // namespace
}  // namespace reel
