#pragma once
// `reel stats merge OUTDIR`: the statistics files of the shards of one job
// (stats.shard-I-of-N.csv, see shard.h) combined into one stats.csv sorted by frame. The merge
// refuses, naming the frames and files, when a shard's file is missing, when the shard files
// disagree on N, when a frame appears twice, or when frames are missing; it never replaces an
// existing stats.csv unless asked to. The shard files are left as they are.

#include <optional>
#include <string>
#include <vector>

namespace reel {

struct StatsMergeOptions {
    std::string stats = "stats.csv";  // the job's output.stats: the merged file's name in the
                                      // folder; the shard files are its shard names
    // Every frame that must be present (the job's frame list). Without it, the frames are
    // expected to run from the smallest to the largest present with one step (the gcd of the
    // gaps), which finds holes but not frames missing at either end.
    std::optional<std::vector<int>> expected_frames;
    bool overwrite = false;  // replace an existing merged file
};

struct StatsMergeResult {
    std::string path;                      // the merged file
    std::vector<std::string> shard_files;  // the files merged, in shard order
    int rows = 0;                          // frames in the merged file
};

StatsMergeResult merge_shard_stats(const std::string& dir, const StatsMergeOptions& options);

// Frame numbers for messages: runs of consecutive frames as "A-B", at most `max_items` items
// ("0-3, 7, 9-12, ... (40 frames)").
std::string frame_list_summary(std::vector<int> frames, std::size_t max_items = 12);

}  // namespace reel
