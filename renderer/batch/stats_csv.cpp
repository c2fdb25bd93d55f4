#include "renderer/batch/stats_csv.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/batch/file_lock.h"
#include "renderer/batch/stale_temporaries.h"
#include "renderer/util/csv_cells.h"
#include "renderer/util/format.h"
#include "renderer/util/temporary_file.h"

namespace reel {

int csv_row_frame(const std::string& row) {
    int frame = -1;
    std::size_t used = 0;
    try {
        frame = std::stoi(row, &used);
    } catch (const std::exception&) {
        return -1;
    }
    return used < row.size() && row[used] == ',' && frame >= 0 ? frame : -1;
}

const std::vector<std::string>& stats_csv_columns() {
    static const std::vector<std::string> columns = {
        "frame",           "time_s",         "triangles",          "build_ms",    "trace_ms",
        "total_ms",        "rays",           "mrays_per_s",        "sah_cost",    "nodes",
        "leaves",          "max_depth",      "max_leaf_tris",      "device",      "build_large_ms",
        "build_medium_ms", "build_small_ms", "primary_rays",       "shadow_rays", "secondary_rays",
        "build_bin_ms",    "build_split_ms", "build_partition_ms", "pose_ms",     "upload_bytes",
        "builder"};
    return columns;
}

std::string stats_csv_header() {
    std::string s;
    for (const std::string& c : stats_csv_columns()) s += (s.empty() ? "" : ",") + c;
    return s;
}

namespace {

std::string row_of(const FrameStats& s, bool with_total_ms) {
    const std::vector<std::string> fields = {
        std::to_string(s.frame),
        format("%.9g", s.time_s),
        std::to_string(s.triangles),
        format("%.3f", s.build_ms),
        format("%.3f", s.trace_ms),
        with_total_ms ? format("%.3f", s.total_ms) : std::string(),
        std::to_string(s.rays),
        format("%.3f", s.mrays_per_s),
        format("%.6f", s.sah_cost),
        std::to_string(s.nodes),
        std::to_string(s.leaves),
        std::to_string(s.max_depth),
        std::to_string(s.max_leaf_tris),
        csv_cell(s.device),
        format("%.3f", s.build_large_ms),
        format("%.3f", s.build_medium_ms),
        format("%.3f", s.build_small_ms),
        std::to_string(s.primary_rays),
        std::to_string(s.shadow_rays),
        std::to_string(s.secondary_rays),
        format("%.3f", s.build_bin_ms),
        format("%.3f", s.build_split_ms),
        format("%.3f", s.build_partition_ms),
        format("%.3f", s.pose_ms),
        std::to_string(s.upload_bytes),
        csv_cell(s.builder)};
    std::string row;
    for (const std::string& f : fields) row += (row.empty() ? "" : ",") + f;
    return row;
}

}  // namespace

std::string to_csv_row(const FrameStats& s) { return row_of(s, true); }

std::string to_stored_csv_row(const FrameStats& s) { return row_of(s, false); }

std::string migrate_csv_row(const std::string& row, const std::string& columns,
                            std::vector<std::string>* dropped) {
    const std::vector<std::string> names = split_csv_line(columns);
    const std::vector<std::string> cells = split_csv_line(row);
    std::map<std::string, std::string> by_name;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) by_name[names[i]] = cells[i];
    std::string out;
    bool first = true;
    for (const std::string& c : stats_csv_columns()) {
        const auto it = by_name.find(c);
        out += (first ? "" : ",") + (it == by_name.end() ? std::string() : csv_cell(it->second));
        first = false;
        if (it != by_name.end()) by_name.erase(it);
    }
    if (dropped)
        for (const auto& [name, cell] : by_name)
            if (std::find(dropped->begin(), dropped->end(), name) == dropped->end())
                dropped->push_back(name);
    return out;
}

StatsCsv::StatsCsv(std::string path, const std::function<bool(int)>& keep)
    : path_(std::move(path)) {
    const FileLock lock(path_ + ".lock", FileLock::Wait::yes);
    {
        // A temporary of this file is only ever written under the lock we hold, so any other one
        // is a dead writer's, whichever host it was on.
        TemporaryName name;
        std::error_code ec;
        const std::filesystem::path file(path_);
        const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
        for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
            if (parse_temporary_name(entry.path().filename().string(), name) &&
                name.target == file.filename().string())
                std::filesystem::remove(entry.path(), ec);
    }
    bool migrated = false;
    std::vector<std::string> dropped;
    std::map<int, std::string> rows = read_rows(&migrated, &dropped);
    const std::size_t read = rows.size();
    std::erase_if(rows, [&](const auto& row) { return !keep(row.first); });
    if (migrated) {
        std::string text = path_ + ": " + std::to_string(read) +
                           " rows were written with other columns; they now have this "
                           "version's, with the columns they lacked empty";
        if (!dropped.empty()) {
            text += " (dropped columns:";
            for (const std::string& d : dropped) text += " " + d;
            text += ")";
        }
        warnings_.push_back(text);
    }
    if (migrated || rows.size() != read || !std::filesystem::exists(path_)) write_rows(rows);
}

void StatsCsv::append(const FrameStats& stats) {
    const FileLock lock(path_ + ".lock", FileLock::Wait::yes);
    std::map<int, std::string> rows = read_rows();
    rows[stats.frame] = to_csv_row(stats);
    write_rows(rows);
}

bool StatsCsv::restore(const std::string& row) {
    const int frame = csv_row_frame(row);
    REEL_CHECK(frame >= 0);
    const FileLock lock(path_ + ".lock", FileLock::Wait::yes);
    std::map<int, std::string> rows = read_rows();
    if (!rows.emplace(frame, row).second) return false;
    write_rows(rows);
    return true;
}

std::set<int> StatsCsv::frames() const {
    const FileLock lock(path_ + ".lock", FileLock::Wait::yes);
    std::set<int> frames;
    for (const auto& [frame, row] : read_rows()) frames.insert(frame);
    return frames;
}

std::map<int, std::string> StatsCsv::read_rows(bool* migrated,
                                               std::vector<std::string>* dropped) const {
    std::map<int, std::string> rows;
    std::error_code missing;
    if (!std::filesystem::exists(path_, missing) && !missing) return rows;  // no file yet
    // A file that exists but cannot be read must not pass for an empty table: the next write
    // would replace every row in it.
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error(FileLoc{path_}, "cannot read the statistics file");
    std::string header;
    if (!std::getline(in, header)) return rows;  // an empty file
    if (!header.empty() && header.back() == '\r') header.pop_back();
    const bool same = header == stats_csv_header();
    if (!same && split_csv_line(header).front() != "frame")
        throw Error(FileLoc{path_, 1},
                    "is not a reel statistics file (its header does not start with 'frame'); "
                    "move it away or choose another output.stats");
    if (migrated) *migrated = !same;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();  // edited on Windows
        const int frame = csv_row_frame(line);
        if (frame < 0) continue;  // not a row: a blank line, or a line cut by a crash of old
        rows[frame] = same ? line : migrate_csv_row(line, header, dropped);
    }
    if (in.bad()) throw Error(FileLoc{path_}, "cannot read the statistics file");
    return rows;
}

void StatsCsv::write_rows(const std::map<int, std::string>& rows) const {
    TemporaryFile temp(path_);
    const TemporaryLock writing(temp.path());  // so --resume elsewhere leaves it alone
    {
        std::ofstream out(temp.path(), std::ios::trunc | std::ios::binary);
        out << stats_csv_header() << '\n';
        for (const auto& [frame, row] : rows) out << row << '\n';
        out.flush();
        if (!out) throw Error(FileLoc{path_}, "cannot write the statistics file");
    }
    temp.commit();
}

}  // namespace reel
