#include "renderer/batch/finished_frames.h"

#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/exr_reader.h"
#include "renderer/batch/exr_writer.h"
#include "renderer/batch/frame_claim.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// The frame's row from its EXR, in this version's columns; empty when the EXR stores none
// (written by a reel from before rows were stored).
std::string stored_row(const std::string& exr) {
    const std::map<std::string, std::string> text = read_exr_text_attributes(exr);
    const auto row = text.find(kStatsRowAttribute);
    const auto columns = text.find(kStatsColumnsAttribute);
    if (row == text.end() || columns == text.end() || csv_row_frame(row->second) < 0) return {};
    return columns->second == stats_csv_header() ? row->second
                                                 : migrate_csv_row(row->second, columns->second);
}

}  // namespace

FinishedFrameRepairs complete_finished_frames(const Job& job, const std::vector<int>& frames,
                                              StatsCsv& csv) {
    FinishedFrameRepairs done;
    const std::set<int> with_rows = csv.frames();
    for (const int f : frames) {
        const std::string exr = frame_path(job, f);
        if (!fs::exists(exr)) continue;
        const std::string preview = preview_path(exr);
        const auto needs_preview = [&] {
            return job.output.writes_previews() && !fs::exists(preview);
        };
        if (with_rows.count(f) && !needs_preview() && !fs::exists(claim_path(exr))) continue;
        const std::optional<FrameClaim> claim = FrameClaim::try_take(exr);
        if (!claim) continue;  // its live holder writes what is missing
        // Decided again under the claim: a holder may have finished the frame meanwhile.
        const bool needs_row = !csv.frames().count(f);
        try {
            if (needs_row) {
                const std::string row = stored_row(exr);
                if (row.empty())
                    done.warnings.push_back(exr +
                                            ": stores no stats.csv row (written by an older "
                                            "reel), so its row stays missing");
                else if (csv.restore(row))
                    done.rows_restored.push_back(f);
            }
            if (needs_preview()) {
                write_png_preview(preview, read_exr_image(exr));
                done.previews_made.push_back(f);
            }
        } catch (const InternalError&) {
            throw;
        } catch (const Error& e) {
            done.warnings.push_back(std::string(e.what()) + "; render the frame again with " +
                                    "--overwrite --frames " + std::to_string(f) + "-" +
                                    std::to_string(f));
        }
    }
    return done;
}

}  // namespace reel
