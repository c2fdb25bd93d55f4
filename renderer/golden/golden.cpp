#include "renderer/golden/golden.h"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/batch/exr_writer.h"
#include "renderer/batch/frame_loop.h"
#include "renderer/util/temporary_file.h"
#include "renderer/util/version.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

std::string absolute(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
}

// The job as `reel render JOB --frames ... --set ...` would load it.
Job load_with(const std::string& job_path, const std::vector<std::string>& sets,
              const std::string& frames) {
    Job job = load_job(job_path, sets);
    if (!frames.empty()) job.frames = parse_frame_range(frames);
    return job;
}

FrameLoopOptions loop_options(bool quiet, bool tty, std::FILE* log, std::FILE* warnings,
                              bool overwrite) {
    FrameLoopOptions o;
    o.quiet = quiet;
    o.tty = tty;
    o.log = log;
    o.warnings = warnings;
    o.overwrite = overwrite;
    return o;
}

// The job's sequence, its warnings printed to `out` once each, as `reel render` prints them: a
// goldens record or check of a scene that lost a texture (textures: skip-broken) or an
// extension must say so, or the goldens pin a wrong picture without a word.
std::unique_ptr<Sequence> open_sequence_saying_warnings(const Job& job, std::FILE* out) {
    std::vector<std::string> warnings;
    std::unique_ptr<Sequence> sequence = open_job_sequence(job, &warnings);
    print_scene_warnings(warnings, out);
    return sequence;
}

bool is_empty_folder(const fs::path& dir) {
    std::error_code ec;
    return !fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec));
}

// The recorded frames among `wanted`, by number; a recorded frame missing on disk is an Error.
FrameFiles golden_frames_on_disk(const GoldenManifest& m, const std::string& dir,
                                 const std::vector<int>& wanted) {
    Job names;
    names.output.dir = dir;
    names.output.pattern = m.pattern;
    FrameFiles files;
    std::error_code ec;
    for (const int f : wanted) {
        if (std::find(m.frame_list.begin(), m.frame_list.end(), f) == m.frame_list.end()) continue;
        const std::string path = frame_path(names, f);
        if (!fs::is_regular_file(path, ec))
            throw Error(path + ": golden frame " + std::to_string(f) + " is listed in " +
                        kGoldenManifestName + " but missing; record the goldens again");
        files.emplace(f, path);
    }
    return files;
}

std::vector<std::string> record_notes(const GoldenManifest& m, const std::string& job_hash,
                                      const std::string& device, const std::string& builder) {
    std::vector<std::string> notes;
    if (job_hash != m.job_hash)
        notes.push_back(
            "the job differs from the recorded one (its file or the --set "
            "overrides changed)");
    if (m.reel_version != reel_version())
        notes.push_back("recorded with reel " + m.reel_version + ", checked with reel " +
                        reel_version());
    if (!m.device.empty() && !device.empty() && m.device != device)
        notes.push_back("recorded on " + m.device + ", checked on " + device);
    if (!m.builder.empty() && m.builder != builder)
        notes.push_back("recorded with the " + m.builder + " builder, checked with " + builder);
    return notes;
}

// Renames `from` over `to` (creating `to`'s folder) when `from` exists.
void move_replacing(const std::string& from, const std::string& to) {
    std::error_code ec;
    if (!fs::exists(from, ec)) return;
    fs::create_directories(fs::path(to).parent_path(), ec);
    fs::rename(from, to, ec);
    if (ec) throw Error(to + ": cannot move the recorded file into place: " + ec.message());
}

}  // namespace

CompareThresholds default_golden_thresholds() {
    CompareThresholds t;
    t.pixel_threshold = 0.01;
    t.max_pixel_fraction = 0.001;
    t.max_abs = 0.1;
    return t;
}

GoldenRecordResult record_goldens(const GoldenRecordOptions& o) {
    const std::string dir = absolute(o.dir);
    const std::string manifest_path = (fs::path(dir) / kGoldenManifestName).string();
    std::error_code ec;
    std::optional<GoldenManifest> earlier;
    if (fs::exists(manifest_path, ec)) {
        if (!o.overwrite)
            throw Error(dir + ": holds goldens already (" + kGoldenManifestName +
                        "); pass --overwrite to record them again");
        earlier = read_golden_manifest(manifest_path);
    } else if (!is_empty_folder(dir) && !o.overwrite) {
        throw Error(dir + ": is not empty and holds no goldens (no " + kGoldenManifestName +
                    "); give an empty or new folder, or pass --overwrite to record into it");
    }
    Job job = load_with(o.job, o.sets, o.frames);
    const std::unique_ptr<Sequence> sequence = open_sequence_saying_warnings(job, o.warnings);
    const std::vector<int> frames = job_frame_list(job, sequence->duration_s());
    if (frames.empty()) throw Error(o.job + ": the job has no frames to record");

    // Render into a staging folder inside `dir` (one file system, so moving a frame is a
    // rename): whatever stops the render (an error, a signal, a full disk), the earlier
    // record stays whole, and the staging folder goes.
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
    const TemporaryFolder staging((fs::path(dir) / ".record-XXXXXX").string());
    job.output.dir = staging.path();
    FrameLoopOptions loop = loop_options(o.quiet, o.tty, o.log, o.warnings, false);
    loop.stop = o.stop;
    const FrameLoopSummary summary = render_job(job, *sequence, loop);
    if (summary.stop_signal != 0)
        throw Error("interrupted: nothing recorded; " +
                    (earlier ? "the earlier goldens in " + dir + " are unchanged"
                             : std::string("run the record again")));

    // Complete: swap it in. The old manifest goes first, so that an interruption among the
    // renames leaves no manifest pairing old and new frames; the new one comes last.
    fs::remove(manifest_path, ec);
    Job final_names = job;
    final_names.output.dir = dir;
    for (const int f : frames) {
        move_replacing(frame_path(job, f), frame_path(final_names, f));
        if (job.output.preview)
            move_replacing(preview_path(frame_path(job, f)),
                           preview_path(frame_path(final_names, f)));
    }
    move_replacing(stats_path(job), stats_path(final_names));
    if (earlier) {
        Job old_names;
        old_names.output.dir = dir;
        old_names.output.pattern = earlier->pattern;
        for (const int f : earlier->frame_list) {
            const std::string old = frame_path(old_names, f);
            if (old == frame_path(final_names, f) &&
                std::find(frames.begin(), frames.end(), f) != frames.end())
                continue;  // replaced by the new record
            fs::remove(old, ec);
            fs::remove(preview_path(old), ec);
        }
    }

    GoldenRecordResult result;
    GoldenManifest& m = result.manifest;
    m.reel_version = reel_version();
    m.recorded_utc = utc_now();
    m.job = o.job;
    m.job_hash = golden_job_hash(o.job, o.sets);
    m.sets = o.sets;
    m.frames = job.frames;
    m.frames.end = frames.back();
    m.frame_list = frames;
    m.pattern = job.output.pattern;
    m.device = summary.device;
    m.builder = job.builder;
    m.thresholds = with_overrides(default_golden_thresholds(), o.thresholds);
    write_golden_manifest(manifest_path, m);
    result.manifest_path = manifest_path;
    return result;
}

GoldenCheckResult check_goldens(const GoldenCheckOptions& o) {
    const std::string dir = absolute(o.dir);
    GoldenCheckResult result;
    const std::string manifest_path = (fs::path(dir) / kGoldenManifestName).string();
    result.manifest = read_golden_manifest(manifest_path);
    const GoldenManifest& m = result.manifest;

    std::vector<std::string> sets = m.sets;
    sets.insert(sets.end(), o.sets.begin(), o.sets.end());
    Job job = load_with(o.job, sets, o.frames);
    if (o.frames.empty()) job.frames = m.frames;
    const std::unique_ptr<Sequence> sequence = open_sequence_saying_warnings(job, o.warnings);
    const std::vector<int> frames = job_frame_list(job, sequence->duration_s());
    // Before rendering: frames the record does not hold, or a golden folder that lost a
    // frame, fail now, not after the render.
    std::vector<int> unrecorded;
    for (const int f : frames)
        if (std::find(m.frame_list.begin(), m.frame_list.end(), f) == m.frame_list.end())
            unrecorded.push_back(f);
    if (!unrecorded.empty())
        throw Error("--frames " + o.frames + ": frame" + (unrecorded.size() > 1 ? "s " : " ") +
                    frame_list_text(unrecorded) + (unrecorded.size() > 1 ? " were" : " was") +
                    " not recorded in " + manifest_path +
                    " (recorded: " + frame_list_text(m.frame_list) + ")");
    const FrameFiles goldens = golden_frames_on_disk(m, dir, frames);

    // A scratch folder of its own (never one that existed before), or the user's empty one.
    std::optional<TemporaryFolder> scratch;
    if (o.out.empty()) {
        scratch.emplace((fs::temp_directory_path() / "reel-golden-check-XXXXXX").string());
        result.render_dir = scratch->path();
    } else {
        result.render_dir = absolute(o.out);
        if (!is_empty_folder(result.render_dir))
            throw Error(result.render_dir +
                        ": is not empty; give an empty or new folder for the check's render");
    }
    job.output.dir = result.render_dir;
    std::error_code ec;
    fs::create_directories(job.output.dir, ec);
    if (ec) throw Error(job.output.dir + ": cannot create the folder: " + ec.message());
    FrameLoopOptions loop = loop_options(o.quiet, o.tty, o.log, o.warnings, false);
    loop.stop = o.stop;
    const FrameLoopSummary summary = render_job(job, *sequence, loop);
    if (summary.stop_signal != 0) throw Error("interrupted: the check did not finish");

    FrameFiles rendered;
    for (const int f : frames) rendered.emplace(f, frame_path(job, f));
    CompareOptions compare;
    compare.thresholds = with_overrides(m.thresholds, o.thresholds);
    // Difference images of the frames that drift, beside the render kept for them; all of
    // them when asked for with a folder.
    compare.diff_dir =
        o.diff_dir.empty() ? (fs::path(result.render_dir) / "diff").string() : absolute(o.diff_dir);
    compare.diff_failing_only = o.diff_dir.empty();
    compare.unreadable_frames_fail = true;
    result.comparison = compare_frames(result.render_dir, rendered, dir, goldens, compare);
    result.notes = record_notes(m, golden_job_hash(o.job, sets), summary.device, job.builder);

    result.render_kept = o.keep || !o.out.empty() || !result.comparison.passed();
    if (scratch && result.render_kept) scratch->keep();
    return result;
}

}  // namespace reel
