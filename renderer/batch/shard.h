#pragma once
// --shard I/N: one process's share of a job's frames, so that a farm (a Slurm job array, a
// Kubernetes Indexed Job) can split a job into N independent processes on shared storage. I is
// 0-based, as SLURM_ARRAY_TASK_ID (with --array=0-N-1) and JOB_COMPLETION_INDEX are. Each shard
// writes its own statistics file (stats.shard-I-of-N.csv), so concurrent shards never write the
// same file; `reel stats merge` (stats_merge.h) combines them into stats.csv.

#include <string>
#include <vector>

namespace reel {

// How the frame list is split. round_robin (the default): shard I takes the frames at
// positions I, I+N, I+2N, ... of the list, so every shard gets early and late frames and a
// scene whose cost grows over time still loads the shards evenly. blocks: shard I takes one
// contiguous run of the list (sizes differ by at most one), so each shard's output is a
// watchable stretch of the sequence.
enum class ShardMode { round_robin, blocks };

struct Shard {
    int index = 0;  // 0 .. count-1
    int count = 1;  // >= 1
    ShardMode mode = ShardMode::round_robin;
};

// "I/N" (--shard) with 0 <= I < N. Errors name `source`.
Shard parse_shard(const std::string& text, ShardMode mode = ShardMode::round_robin,
                  const std::string& source = "--shard");

// "round-robin" or "blocks" (--shard-mode).
ShardMode parse_shard_mode(const std::string& text, const std::string& source = "--shard-mode");
const char* shard_mode_name(ShardMode mode);

// The shard's frames, in the order of `frames`. Across the N shards of one mode every frame is
// selected exactly once.
std::vector<int> shard_frames(const std::vector<int>& frames, const Shard& shard);

// The shard's statistics file name for the job's output.stats: "stats.csv" becomes
// "stats.shard-2-of-8.csv" (the tag goes before the extension of the last path component).
std::string shard_stats_name(const std::string& stats, const Shard& shard);

}  // namespace reel
