#pragma once
// What `--resume` does first for the frames whose EXR is on disk. A frame's files appear in
// one order (EXR, preview, stats.csv row; frame_loop.h), so a render killed between them
// leaves an EXR without its preview or its row, and perhaps the frame's claim file. The EXR
// is whole and is not rendered again; what it lacks is made from it: the preview from its
// pixels, the row from the copy each EXR stores (stats_csv.h, kStatsRowAttribute).

#include <string>
#include <vector>

#include "renderer/batch/stats_csv.h"
#include "renderer/job/job.h"

namespace reel {

struct FinishedFrameRepairs {
    std::vector<int> rows_restored;     // rows given back from the EXR, total_ms empty
    std::vector<int> previews_made;     // previews made again from the EXR
    std::vector<std::string> warnings;  // frames that could not be completed, one line each
};

// Completes each of `frames` that has an EXR: a missing row goes into `csv`, a missing preview
// (when the job writes previews) is made, a dead holder's claim file is removed. A frame whose
// claim a live process holds is left to it.
FinishedFrameRepairs complete_finished_frames(const Job& job, const std::vector<int>& frames,
                                              StatsCsv& csv);

}  // namespace reel
