#include "renderer/batch/shard.h"

#include <filesystem>
#include <regex>

#include "kernels/host/error.h"

namespace reel {

Shard parse_shard(const std::string& text, ShardMode mode, const std::string& source) {
    static const std::regex re(R"(^(\d{1,7})/(\d{1,7})$)");
    std::smatch m;
    if (!std::regex_match(text, m, re))
        throw Error(FileLoc{source},
                    "expected I/N with a 0-based shard index I < N, e.g. 0/4 (got '" + text + "')");
    Shard shard;
    shard.index = std::stoi(m[1]);
    shard.count = std::stoi(m[2]);
    shard.mode = mode;
    if (shard.count < 1) throw Error(FileLoc{source}, "N must be at least 1 (got '" + text + "')");
    if (shard.index >= shard.count)
        throw Error(FileLoc{source}, "the shard index is 0-based and must be below N (got '" +
                                         text +
                                         "'; the shards of N=" + std::to_string(shard.count) +
                                         " are 0.." + std::to_string(shard.count - 1) + ")");
    return shard;
}

ShardMode parse_shard_mode(const std::string& text, const std::string& source) {
    if (text == "round-robin") return ShardMode::round_robin;
    if (text == "blocks") return ShardMode::blocks;
    throw Error(FileLoc{source}, "expected round-robin or blocks (got '" + text + "')");
}

const char* shard_mode_name(ShardMode mode) {
    return mode == ShardMode::blocks ? "blocks" : "round-robin";
}

std::vector<int> shard_frames(const std::vector<int>& frames, const Shard& shard) {
    REEL_CHECK(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count);
    const std::size_t n = frames.size(), count = static_cast<std::size_t>(shard.count);
    const std::size_t index = static_cast<std::size_t>(shard.index);
    std::vector<int> out;
    if (shard.mode == ShardMode::round_robin) {
        for (std::size_t i = index; i < n; i += count) out.push_back(frames[i]);
        return out;
    }
    // Blocks: the first n % count shards take one frame more than the others.
    const std::size_t base = n / count, extra = n % count;
    const std::size_t begin = index * base + std::min(index, extra);
    const std::size_t size = base + (index < extra ? 1 : 0);
    out.assign(frames.begin() + static_cast<std::ptrdiff_t>(begin),
               frames.begin() + static_cast<std::ptrdiff_t>(begin + size));
    return out;
}

std::string shard_stats_name(const std::string& stats, const Shard& shard) {
    const std::filesystem::path path(stats);
    const std::string tag =
        ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
    const std::string name = path.stem().string() + tag + path.extension().string();
    return (path.parent_path() / name).string();
}

}  // namespace reel
