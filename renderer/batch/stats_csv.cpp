#include "renderer/batch/stats_csv.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "kernels/host/error.h"

namespace reel {
namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string quoted(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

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
        "build_bin_ms",    "build_split_ms", "build_partition_ms", "pose_ms",     "upload_bytes"};
    return columns;
}

std::string stats_csv_header() {
    std::string s;
    for (const std::string& c : stats_csv_columns()) s += (s.empty() ? "" : ",") + c;
    return s;
}

std::string to_csv_row(const FrameStats& s) {
    const std::vector<std::string> fields = {std::to_string(s.frame),
                                             format("%.9g", s.time_s),
                                             std::to_string(s.triangles),
                                             format("%.3f", s.build_ms),
                                             format("%.3f", s.trace_ms),
                                             format("%.3f", s.total_ms),
                                             std::to_string(s.rays),
                                             format("%.3f", s.mrays_per_s),
                                             format("%.6f", s.sah_cost),
                                             std::to_string(s.nodes),
                                             std::to_string(s.leaves),
                                             std::to_string(s.max_depth),
                                             std::to_string(s.max_leaf_tris),
                                             quoted(s.device),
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
                                             std::to_string(s.upload_bytes)};
    std::string row;
    for (const std::string& f : fields) row += (row.empty() ? "" : ",") + f;
    return row;
}

StatsCsv::StatsCsv(std::string path, const std::function<bool(int)>& keep)
    : path_(std::move(path)) {
    if (std::ifstream in(path_); in) {
        std::string line;
        std::getline(in, line);
        if (line != stats_csv_header()) {
            warnings_.push_back(path_ +
                                " has other columns than this version of reel writes; "
                                "its rows are dropped");
        } else {
            while (std::getline(in, line)) {
                const int frame = csv_row_frame(line);
                if (frame >= 0 && keep(frame)) rows_[frame] = line;
            }
        }
    }
    rewrite();
    last_frame_ = rows_.empty() ? -1 : rows_.rbegin()->first;
}

StatsCsv::~StatsCsv() {
    try {
        close();
    } catch (const std::exception&) {
        // Destructors must not throw; close() reports the error to callers that want it.
    }
}

void StatsCsv::append(const FrameStats& stats) {
    REEL_CHECK(!closed_);
    const std::string row = to_csv_row(stats);
    if (rows_.count(stats.frame) || stats.frame < last_frame_) needs_rewrite_ = true;
    rows_[stats.frame] = row;
    last_frame_ = std::max(last_frame_, stats.frame);
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    out << row << '\n';
    out.flush();
    if (!out) throw Error(FileLoc{path_}, "cannot append to the statistics file");
}

void StatsCsv::close() {
    if (closed_) return;
    closed_ = true;
    if (needs_rewrite_) rewrite();
}

void StatsCsv::rewrite() const {
    const std::string temp = path_ + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::trunc | std::ios::binary);
        out << stats_csv_header() << '\n';
        for (const auto& [frame, row] : rows_) out << row << '\n';
        out.flush();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temp, ignored);
            throw Error(FileLoc{path_}, "cannot write the statistics file");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, path_, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw Error(FileLoc{path_}, "cannot replace the statistics file: " + ec.message());
    }
}

}  // namespace reel
