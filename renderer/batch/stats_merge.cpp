#include "renderer/batch/stats_merge.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <regex>
#include <set>

#include "kernels/host/error.h"
#include "renderer/batch/shard.h"
#include "renderer/batch/stats_csv.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

std::string regex_escape(const std::string& s) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    return std::regex_replace(s, special, R"(\$&)");
}

struct ShardFile {
    int index = 0, count = 0;
    fs::path path;
};

// The shard files of `stats` in `folder`, sorted by (count, index).
std::vector<ShardFile> find_shard_files(const fs::path& folder, const std::string& stats) {
    const fs::path name(fs::path(stats).filename());
    const std::regex re("^" + regex_escape(name.stem().string()) +
                        R"(\.shard-(\d{1,7})-of-(\d{1,7}))" +
                        regex_escape(name.extension().string()) + "$");
    std::vector<ShardFile> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string file = entry.path().filename().string();
        std::smatch m;
        if (!entry.is_regular_file() || !std::regex_match(file, m, re)) continue;
        files.push_back({std::stoi(m[1]), std::stoi(m[2]), entry.path()});
    }
    if (ec) throw Error(FileLoc{folder.string()}, "cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end(), [](const ShardFile& a, const ShardFile& b) {
        return std::pair(a.count, a.index) < std::pair(b.count, b.index);
    });
    return files;
}

// Checks that the files are shards 0..N-1 of one N.
void check_shard_set(const std::vector<ShardFile>& files, const fs::path& folder,
                     const std::string& stats) {
    if (files.empty()) {
        const fs::path name = fs::path(stats).filename();
        throw Error(FileLoc{folder.string()},
                    "no shard statistics files (" + name.stem().string() + ".shard-I-of-N" +
                        name.extension().string() +
                        ") to merge; `reel render --shard I/N` writes them");
    }
    const int count = files.front().count;
    for (const ShardFile& f : files)
        if (f.count != count)
            throw Error(
                FileLoc{folder.string()},
                "shard files of different shard counts: " + files.front().path.filename().string() +
                    " and " + f.path.filename().string() +
                    "; remove the files of the run that is not wanted");
    std::vector<std::string> missing;
    std::size_t next = 0;
    for (int i = 0; i < count; ++i) {
        if (next < files.size() && files[next].index == i) {
            ++next;
            continue;
        }
        missing.push_back(fs::path(shard_stats_name(stats, Shard{i, count})).filename().string());
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
        throw Error(FileLoc{folder.string()},
                    "missing shard statistics file" + std::string(missing.size() > 1 ? "s " : " ") +
                        list + " (of " + std::to_string(count) +
                        " shards); render the missing shards (with --resume) first");
    }
}

// The frames from `first` to `last` with the gcd of the gaps between `present` frames.
std::vector<int> inferred_frames(const std::set<int>& present) {
    int step = 0;
    for (auto it = present.begin(); std::next(it) != present.end(); ++it)
        step = std::gcd(step, *std::next(it) - *it);
    if (step == 0) step = 1;
    std::vector<int> frames;
    for (int f = *present.begin(); f <= *present.rbegin(); f += step) frames.push_back(f);
    return frames;
}

// For missing frames, which shard should have rendered them: the mode under which every
// present row sits in its own file's shard, if any.
std::string missing_by_shard(const std::vector<int>& expected, const std::vector<int>& missing,
                             const std::vector<ShardFile>& files,
                             const std::map<int, std::vector<std::size_t>>& owners) {
    for (const ShardMode mode : {ShardMode::round_robin, ShardMode::blocks}) {
        std::vector<std::set<int>> share;
        for (const ShardFile& f : files) {
            const std::vector<int> s = shard_frames(expected, Shard{f.index, f.count, mode});
            share.emplace_back(s.begin(), s.end());
        }
        bool fits = true;
        for (const auto& [frame, in] : owners)
            for (const std::size_t i : in) fits = fits && share[i].count(frame);
        if (!fits) continue;
        std::string text;
        for (std::size_t i = 0; i < files.size(); ++i) {
            std::vector<int> lacks;
            for (const int f : missing)
                if (share[i].count(f)) lacks.push_back(f);
            if (lacks.empty()) continue;
            text += (text.empty() ? "" : "; ") + files[i].path.filename().string() + " (" +
                    shard_mode_name(mode) + " shard " + std::to_string(files[i].index) +
                    ") lacks " + frame_list_summary(lacks);
        }
        return text;
    }
    return "";
}

void write_merged(const fs::path& path, const std::map<int, std::string>& rows) {
    const std::string temp = path.string() + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::trunc | std::ios::binary);
        out << stats_csv_header() << '\n';
        for (const auto& [frame, row] : rows) out << row << '\n';
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temp, ignored);
            throw Error(FileLoc{path.string()}, "cannot write the merged statistics file");
        }
    }
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw Error(FileLoc{path.string()},
                    "cannot rename the merged file into place: " + ec.message());
    }
}

}  // namespace

std::string frame_list_summary(std::vector<int> frames, std::size_t max_items) {
    std::sort(frames.begin(), frames.end());
    std::vector<std::string> items;
    for (std::size_t i = 0; i < frames.size();) {
        std::size_t j = i;
        while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
        items.push_back(j == i ? std::to_string(frames[i])
                               : std::to_string(frames[i]) + "-" + std::to_string(frames[j]));
        i = j + 1;
    }
    std::string text;
    for (std::size_t i = 0; i < items.size() && i < max_items; ++i)
        text += (i ? ", " : "") + items[i];
    if (items.size() > max_items) text += ", ... (" + std::to_string(frames.size()) + " frames)";
    return text;
}

StatsMergeResult merge_shard_stats(const std::string& dir, const StatsMergeOptions& options) {
    const fs::path stats(options.stats);
    const fs::path folder = (fs::path(dir) / stats).parent_path();
    if (!fs::is_directory(folder)) throw Error(FileLoc{folder.string()}, "no such folder");
    StatsMergeResult result;
    result.path = (fs::path(dir) / stats).string();
    if (!options.overwrite && fs::exists(result.path))
        throw Error(FileLoc{result.path}, "exists already; use --overwrite to replace it");

    const std::vector<ShardFile> files = find_shard_files(folder, options.stats);
    check_shard_set(files, folder, options.stats);

    std::map<int, std::string> rows;                 // frame -> row
    std::map<int, std::vector<std::size_t>> owners;  // frame -> files it is in
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string path = files[i].path.string();
        result.shard_files.push_back(path);
        std::ifstream in(path, std::ios::binary);
        std::string line;
        if (!in || !std::getline(in, line))
            throw Error(FileLoc{path}, "cannot read the statistics file (or it is empty)");
        // A shard file of another version's columns is merged in this version's
        // (migrate_csv_row): the columns its rows lack stay empty.
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string header = line;
        if (header.rfind("frame,", 0) != 0)
            throw Error(FileLoc{path, 1},
                        "is not a reel statistics file (its header does not start with 'frame')");
        for (int number = 2; std::getline(in, line); ++number) {
            if (line.empty()) continue;
            const int frame = csv_row_frame(line);
            if (frame < 0) throw Error(FileLoc{path, number}, "not a statistics row");
            owners[frame].push_back(i);
            rows.emplace(frame,
                         header == stats_csv_header() ? line : migrate_csv_row(line, header));
        }
    }

    std::vector<std::string> problems;
    std::string duplicates;
    int duplicate_count = 0;
    for (const auto& [frame, in] : owners) {
        if (in.size() < 2) continue;
        if (++duplicate_count > 12) continue;
        std::string where;
        for (const std::size_t i : in)
            where += (where.empty() ? "" : ", ") + files[i].path.filename().string();
        duplicates += (duplicates.empty() ? "" : "; ") + std::to_string(frame) + " in " + where;
    }
    if (duplicate_count > 0)
        problems.push_back(std::to_string(duplicate_count) + " duplicate frame" +
                           (duplicate_count > 1 ? "s: " : ": ") + duplicates +
                           (duplicate_count > 12 ? "; ..." : ""));

    std::set<int> present;
    for (const auto& [frame, in] : owners) present.insert(frame);
    if (present.empty() && !options.expected_frames)
        problems.push_back("the shard files hold no rows");
    const std::vector<int> expected = options.expected_frames ? *options.expected_frames
                                      : present.empty()       ? std::vector<int>{}
                                                              : inferred_frames(present);
    std::vector<int> missing, unexpected;
    const std::set<int> expected_set(expected.begin(), expected.end());
    for (const int f : expected)
        if (!present.count(f)) missing.push_back(f);
    for (const int f : present)
        if (!expected_set.count(f)) unexpected.push_back(f);
    if (!missing.empty()) {
        const std::string by_shard = missing_by_shard(expected, missing, files, owners);
        problems.push_back(std::to_string(missing.size()) + " missing frame" +
                           (missing.size() > 1 ? "s " : " ") + frame_list_summary(missing) +
                           (by_shard.empty() ? "" : " (" + by_shard + ")") +
                           "; render them with --resume, then merge again");
    }
    if (!unexpected.empty())
        problems.push_back("frames outside the expected list: " + frame_list_summary(unexpected));
    if (!problems.empty()) {
        std::string message = "cannot merge " + std::to_string(files.size()) + " shard files: ";
        for (std::size_t i = 0; i < problems.size(); ++i)
            message += (i ? "; and " : "") + problems[i];
        throw Error(FileLoc{folder.string()}, message);
    }
    write_merged(result.path, rows);
    result.rows = static_cast<int>(rows.size());
    return result;
}

}  // namespace reel
