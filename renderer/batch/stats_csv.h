#pragma once
// stats.csv: one row of build and trace statistics per rendered frame, header first, each row
// on disk as soon as its frame is. The file always describes frames that exist: when a render
// starts, rows of an older run are kept only for frames the caller says are still valid (their
// EXR exists), and a frame rendered again replaces its row, so --resume, partial re-renders and
// concurrent renders leave one consistent table.

#include <functional>
#include <map>
#include <set>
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
    // Posing a rig on the device (renderer/trace/device_rig.h), device time; 0 for host geometry.
    double pose_ms = 0;
    // Host->device bytes of the frame: its triangles and attributes, or only the rig pose,
    // plus materials, lights and textures when they changed.
    long long upload_bytes = 0;
    std::string builder;  // the BVH builder that built the frame's tree (bvh.builder's name)
};

// The column names in order: DESIGN.md's required columns, the per-stage build columns, the
// ray counts by kind, the per-kernel-kind build columns, then pose_ms, upload_bytes and builder.
const std::vector<std::string>& stats_csv_columns();
std::string stats_csv_header();               // the columns joined by commas, no newline
std::string to_csv_row(const FrameStats& s);  // no newline; text fields quoted as RFC 4180 needs
// The frame number a row starts with (a non-negative integer, then a comma), or -1.
int csv_row_frame(const std::string& row);

// Each frame's EXR stores its row and the columns it was written with under these names, so
// that `--resume` can give back a row that a killed render never wrote (frame_loop.h). The
// stored row has total_ms empty: the frame's wall time is not over when its EXR is written.
inline constexpr const char* kStatsColumnsAttribute = "reel:stats_columns";
inline constexpr const char* kStatsRowAttribute = "reel:stats_row";
std::string to_stored_csv_row(const FrameStats& s);

// `row`, written under the header `columns`, in this version's columns: each cell goes to the
// column of its name, and columns the row lacks stay empty. Cells of columns this version does
// not write are dropped; their names are added to `dropped` when given.
std::string migrate_csv_row(const std::string& row, const std::string& columns,
                            std::vector<std::string>* dropped = nullptr);

// stats.csv, shared by every process that renders into the folder: concurrent renders of one
// job (frame_claim.h) and its shards each change it as one read-modify-write of the file under
// an exclusive lock on "<path>.lock" (file_lock.h), written through a temporary name and a
// rename. No process rewrites it from rows it holds in memory, so none erases another's rows,
// and a reader never sees half a row. One file that is always the whole table was chosen over
// a file per process merged at the end: it can be read while the render runs, and a process
// killed at any point leaves nothing to merge.
class StatsCsv {
  public:
    // Opens `path` (its folder must exist), creating it with the header. Rows of frames for
    // which keep(frame) is false (the EXR is gone, or the frame is another shard's) are
    // dropped. Rows of another version's columns are migrated (migrate_csv_row), never
    // dropped; a file whose header is not a reel statistics header is an Error, and is left
    // as it is.
    StatsCsv(std::string path, const std::function<bool(int)>& keep);
    StatsCsv(const StatsCsv&) = delete;
    StatsCsv& operator=(const StatsCsv&) = delete;

    // Adds the frame's row, or replaces the row it has; the file stays sorted by frame.
    void append(const FrameStats& stats);
    // Adds `row` (in this version's columns) unless its frame has a row; true when it added it.
    bool restore(const std::string& row);
    // The frames that have a row now.
    std::set<int> frames() const;

    const std::string& path() const { return path_; }
    // About rows migrated from other columns, once, from the constructor.
    const std::vector<std::string>& warnings() const { return warnings_; }

  private:
    // The file's rows by frame, in this version's columns; `migrated` tells whether any row
    // had other columns. Call with the lock held.
    std::map<int, std::string> read_rows(bool* migrated = nullptr,
                                         std::vector<std::string>* dropped = nullptr) const;
    void write_rows(const std::map<int, std::string>& rows) const;

    std::string path_;
    std::vector<std::string> warnings_;
};

}  // namespace reel
