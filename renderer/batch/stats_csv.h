#pragma once
// stats.csv: one row of build and trace statistics per rendered frame, header first, each row
// flushed as soon as its frame is on disk. The file always describes frames that exist: when a
// render starts, rows of an older run are kept only for frames the caller says are still valid
// (their EXR exists and is not re-rendered now), so --resume and partial re-renders leave one
// consistent table.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace reel {

struct FrameStats {
    int frame = 0;
    double time_s = 0;  // scene time the frame was evaluated at
    int triangles = 0;
    double build_ms = 0;     // BVH build: device kernel time (profiling events), host time for
                             // host builders
    double trace_ms = 0;     // trace kernels, device time
    double total_ms = 0;     // host wall time of the whole frame, evaluation to file on disk
    long long rays = 0;      // primary + shadow + secondary
    double mrays_per_s = 0;  // rays / trace time
    double sah_cost = 0;
    int nodes = 0, leaves = 0, max_depth = 0, max_leaf_tris = 0;
    std::string device;
    double build_large_ms = 0, build_medium_ms = 0, build_small_ms = 0;   // per build stage
    double build_bin_ms = 0, build_split_ms = 0, build_partition_ms = 0;  // per kernel kind
    long long primary_rays = 0, shadow_rays = 0, secondary_rays = 0;
    // Posing a rig on the device (renderer/device_rig.h), device time; 0 for host geometry.
    double pose_ms = 0;
    // Host->device bytes of the frame: its triangles and attributes, or only the rig pose,
    // plus materials, lights and textures when they changed.
    long long upload_bytes = 0;
};

// The column names in order: DESIGN.md's required columns, the per-stage build columns, the
// ray counts by kind, the per-kernel-kind build columns, then pose_ms and upload_bytes.
const std::vector<std::string>& stats_csv_columns();
std::string stats_csv_header();               // the columns joined by commas, no newline
std::string to_csv_row(const FrameStats& s);  // no newline; text fields quoted as RFC 4180 needs
// The frame number a row starts with (a non-negative integer, then a comma), or -1.
int csv_row_frame(const std::string& row);

class StatsCsv {
  public:
    // Opens `path` (its folder must exist) and rewrites it at once, through a temporary file and
    // a rename, as the header plus the rows of the existing file for which keep(frame) is true.
    // An existing file with other columns keeps no rows (see warnings()).
    StatsCsv(std::string path, const std::function<bool(int)>& keep);
    ~StatsCsv();
    StatsCsv(const StatsCsv&) = delete;
    StatsCsv& operator=(const StatsCsv&) = delete;

    // Appends one row and flushes it; replaces a kept row of the same frame.
    void append(const FrameStats& stats);

    // Rewrites the file sorted by frame if rows were appended out of order or replaced. Called
    // by the destructor too (where errors are swallowed); call it to see them.
    void close();

    const std::string& path() const { return path_; }
    const std::vector<std::string>& warnings() const { return warnings_; }

  private:
    void rewrite() const;

    std::string path_;
    std::map<int, std::string> rows_;  // frame -> row text
    std::vector<std::string> warnings_;
    bool needs_rewrite_ = false;
    bool closed_ = false;
    int last_frame_ = -1;
};

}  // namespace reel
