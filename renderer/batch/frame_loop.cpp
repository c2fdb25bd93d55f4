#include "renderer/batch/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "bvh/tree_stats.h"
#include "kernels/host/error.h"
#include "renderer/batch/builder_choice.h"
#include "renderer/batch/exr_writer.h"
#include "renderer/batch/fault_point.h"
#include "renderer/batch/finished_frames.h"
#include "renderer/batch/frame_claim.h"
#include "renderer/batch/frame_writer.h"
#include "renderer/batch/progress.h"
#include "renderer/batch/stale_temporaries.h"
#include "renderer/batch/stats_csv.h"
#include "renderer/trace/frame_renderer.h"
#include "renderer/util/format.h"
#include "renderer/util/median.h"
#include "renderer/util/version.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// What the main thread hands to the writer for one frame.
struct FrameOutput {
    int frame = 0;
    Image image;
    TreeStats tree;  // of the frame's BVH, for stats.csv (FrameWork::tree)
    FrameStats stats;
    double render_ms = 0;  // main-thread wall time of the frame
};

// The frame's numbers from its device work (FrameWork names them) into its stats row.
void copy_work_stats(const FrameWork& work, FrameStats& s) {
    s.pose_ms = work.pose_ms;
    s.triangles = work.triangles;
    s.build_ms = work.build_ms;
    s.build_large_ms = work.build_large_ms;
    s.build_medium_ms = work.build_medium_ms;
    s.build_small_ms = work.build_small_ms;
    s.build_bin_ms = work.build_bin_ms;
    s.build_split_ms = work.build_split_ms;
    s.build_partition_ms = work.build_partition_ms;
    s.upload_bytes = work.upload_bytes;
    s.builder = work.builder;
    s.trace_ms = work.trace_ms;
    s.primary_rays = work.primary_rays;
    s.shadow_rays = work.shadow_rays;
    s.secondary_rays = work.secondary_rays;
    s.rays = work.rays();
    s.mrays_per_s = work.trace_ms > 0 ? work.rays() / (work.trace_ms * 1e3) : 0.0;
}

std::vector<ExrAttribute> frame_attributes(const Job& job, const FrameStats& s) {
    const BuildSettings& b = job.bvh;
    return {{"Software", std::string("reel ") + reel_version()},
            {"reel:version", std::string(reel_version())},
            {"reel:job", job.path},
            {"reel:scene", job.scene},
            {"reel:frame", s.frame},
            {"reel:time_s", static_cast<float>(s.time_s)},
            {"reel:spp", job.render.spp},
            // The builder that built the frame's tree (bvh.builder: auto names no builder);
            // the job's when none did (an empty frame).
            {"reel:builder", s.builder.empty() ? job.builder : s.builder},
            {"reel:bins", b.bins},
            {"reel:leaf_size", b.leaf_size},
            {"reel:max_leaf_size", b.max_leaf_size},
            {"reel:k_traversal", b.k_traversal},
            {"reel:k_intersect", b.k_intersect},
            {"reel:triangles", s.triangles},
            {"reel:build_ms", static_cast<float>(s.build_ms)},
            {"reel:trace_ms", static_cast<float>(s.trace_ms)},
            {"reel:sah_cost", static_cast<float>(s.sah_cost)},
            {"reel:device", s.device},
            {kStatsColumnsAttribute, stats_csv_header()},
            {kStatsRowAttribute, to_stored_csv_row(s)}};
}

}  // namespace

std::string FrameLoopSummary::line() const {
    std::string s =
        "rendered " + std::to_string(rendered) + " of " + std::to_string(frames) + " frames (" +
        std::to_string(skipped) + " skipped" +
        (taken_by_others > 0 ? ", " + std::to_string(taken_by_others) + " taken by other processes"
                             : "") +
        (left > 0 ? ", " + std::to_string(left) + " left" : "") + ") in " +
        format("%.1f", total_s) + " s";
    if (rendered > 0)
        s += ": mean build " + format("%.1f", mean_build_ms) + " ms, trace " +
             format("%.1f", mean_trace_ms) + " ms, frame " + format("%.1f", mean_total_ms) +
             " ms on " + device;
    return s;
}

std::string FrameLoopSummary::text() const {
    std::string s = line() + "\n";
    if (rendered == 0) return s;
    auto row = [&](const char* what, double mean, double med, double max) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %s ms: mean %.1f  median %.1f  max %.1f\n", what, mean,
                      med, max);
        s += buf;
    };
    row("build", mean_build_ms, median_build_ms, max_build_ms);
    row("trace", mean_trace_ms, median_trace_ms, max_trace_ms);
    s += "  mean SAH cost " + format("%.2f", mean_sah_cost) + "\n";
    return s;
}

Camera resolve_camera(const Job& job, const FrameScene& scene) {
    if (job.camera.pose) return *job.camera.pose;
    // camera: {gltf: N} was handed to the sequence (SequenceOptions), so the scene's camera is
    // the chosen one.
    if (scene.camera) return *scene.camera;
    return framing_camera(scene.triangles);
}

std::unique_ptr<Sequence> open_job_sequence(const Job& job, std::vector<std::string>* warnings) {
    // The job's animation, camera: {gltf: N}, fps and frames.missing (job.h).
    const SequenceOptions options = sequence_options(job);
    try {
        return open_sequence(job.scene, options, warnings);
    } catch (const InternalError&) {
        throw;
    } catch (const Error& e) {
        throw Error(job.scene_loc, e.what());
    }
}

FrameLoopSummary render_job(const Job& job, const FrameLoopOptions& options) {
    std::vector<std::string> scene_warnings;
    const std::unique_ptr<Sequence> sequence = open_job_sequence(job, &scene_warnings);
    print_scene_warnings(scene_warnings, options.warnings);
    return render_job(job, *sequence, options);
}

namespace {

using Warn = std::function<void(const std::string&)>;

// A resumed render first clears what killed ones left: temporaries of any frame of the job
// (a dead shard's too) and of the statistics file whose writer is gone, never a live one's.
StaleTemporaries clear_stale_temporaries(const Job& job, const std::vector<int>& job_frames,
                                         const std::string& stats_path, const Warn& warn) {
    std::vector<std::string> targets = {stats_path};
    for (const int f : job_frames) {
        targets.push_back(frame_path(job, f));
        targets.push_back(preview_path(targets.back()));
    }
    StaleTemporaries stale = remove_stale_temporaries(targets);
    for (const std::string& line : stale.removed) warn(line);
    for (const std::string& line : stale.kept) warn(line);
    return stale;
}

// What can be decided before rendering: without --overwrite or --resume, an existing frame
// stops the render before anything is written.
std::vector<int> frames_to_render(const Job& job, const std::vector<int>& frames,
                                  const FrameLoopOptions& options) {
    std::vector<int> todo;
    for (const int f : frames) {
        const std::string path = frame_path(job, f);
        if (!fs::exists(path) || options.overwrite) {
            todo.push_back(f);
        } else if (!options.resume) {
            throw Error(FileLoc{path},
                        "the frame exists already; use --overwrite to replace it "
                        "or --resume to render only missing frames");
        }
    }
    return todo;
}

// The output folder and the folder of every frame to render; Error when the output folder
// cannot be made.
void create_output_folders(const Job& job, const std::vector<int>& todo) {
    std::error_code ec;
    fs::create_directories(job.output.dir, ec);
    for (const int f : todo) fs::create_directories(fs::path(frame_path(job, f)).parent_path(), ec);
    if (!fs::is_directory(job.output.dir))
        throw Error(FileLoc{job.output.dir, 0, 0, "output.dir"},
                    "cannot create the output folder" + (ec ? ": " + ec.message() : ""));
}

// Frames a killed render left without their row or preview (finished_frames.h), completed
// from their EXRs and counted in `summary`.
void complete_finished(const Job& job, const std::vector<int>& frames, StatsCsv& csv,
                       const FrameLoopOptions& options, const Warn& warn,
                       FrameLoopSummary& summary) {
    const FinishedFrameRepairs repairs = complete_finished_frames(job, frames, csv);
    for (const std::string& w : repairs.warnings) warn(w);
    summary.rows_restored += static_cast<int>(repairs.rows_restored.size());
    summary.previews_made += static_cast<int>(repairs.previews_made.size());
    std::string completed;
    const auto add = [&](const std::vector<int>& done, const char* what) {
        if (done.empty()) return;
        completed += (completed.empty() ? "" : ", ") + std::to_string(done.size()) + " " + what +
                     " (frames " + frame_list_text(done) + ")";
    };
    add(repairs.rows_restored, "stats.csv rows");
    add(repairs.previews_made, "previews");
    if (!options.quiet && !completed.empty()) {
        std::fprintf(options.log, "finished frames completed from their EXRs: %s\n",
                     completed.c_str());
        std::fflush(options.log);
    }
}

// Another host's temporaries of the frame at `path` were written under the claim that is now
// ours, so their writer is gone.
void remove_other_hosts_temporaries(StaleTemporaries& stale, const std::string& path,
                                    const Warn& warn) {
    for (const std::string& target : {path, preview_path(path)}) {
        const auto [first, last] = stale.other_hosts.equal_range(target);
        for (auto it = first; it != last; ++it)
            if (std::error_code gone; fs::remove(it->second, gone))
                warn(it->second + ": removed, its writer on another host held the " +
                     "frame's claim, which is free now");
        stale.other_hosts.erase(first, last);
    }
}

// What `work` measured, as bvh.builder: auto learns from it.
FrameMeasurement measurement(const FrameWork& work, const RayCounts& bound) {
    FrameMeasurement m;
    m.builder = work.builder;
    m.triangles = work.triangles;
    m.build_ms = work.build_ms;
    m.trace_ms = work.trace_ms;
    m.layout_ms = work.layout_ms;
    m.rays = {static_cast<double>(work.primary_rays), static_cast<double>(work.shadow_rays),
              static_cast<double>(work.secondary_rays)};
    m.bound = bound;
    return m;
}

// Frame `f` evaluated and rendered on the device, timed from evaluation on. With `choice`
// (bvh.builder: auto) it picks the frame's builder and learns from the frame.
FrameOutput render_frame(int f, const Job& job, const Sequence& sequence, FrameRenderer& renderer,
                         BuilderChoice* choice, const std::string& device) {
    const Clock::time_point start = Clock::now();
    const Rig* rig = sequence.rig();
    FrameOutput out;
    out.frame = f;
    out.stats.frame = f;
    out.stats.time_s = f / job.fps;
    out.stats.device = device;
    RigPose pose;
    FrameScene scene =
        rig ? sequence.evaluate_posed(out.stats.time_s, pose) : sequence.evaluate(out.stats.time_s);
    scene.lights.insert(scene.lights.end(), job.lights.begin(), job.lights.end());
    RayCounts bound;
    if (choice) {
        bound = ray_bound(scene, job.render);
        renderer.use_builder(choice->choose(
            static_cast<double>(rig ? rig->triangles.size() : scene.triangles.size()), bound));
    }
    FrameWork work =
        renderer.render(scene, rig ? &pose : nullptr, resolve_camera(job, scene), job.render);
    if (choice) choice->record(measurement(work, bound));
    out.image = std::move(work.image);
    out.tree = work.tree;
    copy_work_stats(work, out.stats);
    out.render_ms = ms_between(start, Clock::now());
    return out;
}

// What the writer thread keeps of the frames it wrote, for the summary.
struct WrittenFrames {
    std::vector<double> build_ms, trace_ms, sah_costs;
    int dropped = 0;  // rendered, but another process wrote the frame meanwhile
};

// The writer thread's work for one frame: its EXR, preview and stats.csv row, in that order.
void write_frame(FrameOutput& output, const std::string& path, const Job& job,
                 const FrameLoopOptions& options, const std::optional<FaultPoint>& fault,
                 StatsCsv& csv, Progress& progress, WrittenFrames& written, const Warn& warn) {
    const Clock::time_point write_start = Clock::now();
    FrameStats& s = output.stats;
    const TreeStats& tree = output.tree;
    s.sah_cost = tree.sah_cost;
    s.nodes = tree.nodes;
    s.leaves = tree.leaves;
    s.max_depth = tree.max_depth;
    s.max_leaf_tris = tree.max_leaf_tris;
    // Only where claims are not honoured (a shared folder without working locks) can another
    // process have finished the frame meanwhile; its copy is as good, and keeping it keeps one
    // row per frame.
    if (options.resume && fs::exists(path)) {
        warn(path +
             ": written by another process while this one rendered it "
             "(are file locks honoured on this folder?); this copy is "
             "dropped");
        ++written.dropped;
        return;
    }
    // Without --overwrite the frame did not exist when the loop started; if another process
    // wrote it since, this refuses rather than clobbers.
    write_exr(path, output.image, frame_attributes(job, s),
              ExrWriteOptions{job.output.half, options.overwrite},
              [&] { reach_fault_point(fault, "exr-temporary", s.frame); });
    reach_fault_point(fault, "exr", s.frame);
    if (job.output.writes_previews())
        write_png_preview(preview_path(path), as_stored_in_exr(output.image, job.output.half));
    reach_fault_point(fault, "preview", s.frame);
    s.total_ms = output.render_ms + ms_between(write_start, Clock::now());
    csv.append(s);
    reach_fault_point(fault, "row", s.frame);
    written.build_ms.push_back(s.build_ms);
    written.trace_ms.push_back(s.trace_ms);
    written.sah_costs.push_back(s.sah_cost);
    progress.frame_done(s);
}

// The build and trace means, medians and maxima and the mean SAH cost of the written frames.
void summarise_written(const WrittenFrames& written, FrameLoopSummary& summary) {
    if (written.build_ms.empty()) return;
    auto mean = [](const std::vector<double>& v) {
        double sum = 0;
        for (const double x : v) sum += x;
        return sum / static_cast<double>(v.size());
    };
    summary.mean_build_ms = mean(written.build_ms);
    summary.median_build_ms = median(written.build_ms);
    summary.max_build_ms = *std::max_element(written.build_ms.begin(), written.build_ms.end());
    summary.mean_trace_ms = mean(written.trace_ms);
    summary.median_trace_ms = median(written.trace_ms);
    summary.max_trace_ms = *std::max_element(written.trace_ms.begin(), written.trace_ms.end());
    summary.mean_sah_cost = mean(written.sah_costs);
}

// Renders the frames of `todo` this process can claim, each handed to the writer thread; the
// device is opened for the first frame claimed, so a render that finds every frame taken by
// others touches no device.
void render_frames(const Job& job, const Sequence& sequence, const FrameLoopOptions& options,
                   const std::vector<int>& todo, const std::optional<FaultPoint>& fault,
                   StatsCsv& csv, StaleTemporaries& stale, const Warn& warn,
                   FrameLoopSummary& summary) {
    std::optional<RenderDevice> device;
    std::unique_ptr<FrameRenderer> renderer;
    std::optional<BuilderChoice> choice;  // bvh.builder: auto
    if (job.builder == kAutoBuilder) choice.emplace(device_frame_builder_names());
    // Filled by the writer thread only, read after writer.finish() joined it.
    WrittenFrames written;
    Progress progress(options.log, options.tty, options.quiet, static_cast<int>(todo.size()));
    int pushed = 0;
    // Frames another live process had claimed are tried once more after the others: a holder
    // that died meanwhile has left its frames free.
    std::vector<int> pending = todo, taken;
    std::size_t next = 0;
    bool retrying = false;
    {
        FrameWriter writer(options.queue_capacity);
        while (true) {
            if (next == pending.size()) {
                if (retrying || taken.empty()) break;
                pending = std::exchange(taken, {});
                next = 0;
                retrying = true;
            }
            if (options.stop && options.stop->load() != 0) {
                summary.stop_signal = options.stop->load();
                break;
            }
            const int f = pending[next++];
            const std::string path = frame_path(job, f);
            std::string holder;
            std::optional<FrameClaim> claim = FrameClaim::try_take(path, &holder);
            if (!claim) {
                if (!options.resume)
                    throw Error(FileLoc{path}, "is being rendered by " + holder +
                                                   "; use --resume to render only the "
                                                   "frames nobody has taken");
                taken.push_back(f);
                continue;
            }
            if (options.resume && fs::exists(path)) {  // finished by another since
                ++summary.skipped;
                continue;
            }
            remove_other_hosts_temporaries(stale, path, warn);
            reach_fault_point(fault, "claimed", f);
            if (!renderer) {
                device.emplace(job.device);
                if (!device->warning().empty()) warn(device->warning());
                summary.device = device->name();
                renderer = std::make_unique<FrameRenderer>(
                    *device, choice ? choice->candidates().front() : job.builder, job.bvh,
                    sequence.rig());
            }
            auto output = std::make_shared<FrameOutput>(render_frame(
                f, job, sequence, *renderer, choice ? &*choice : nullptr, summary.device));
            // The claim goes with the frame to the writer and is released when its last file is
            // on disk.
            auto held = std::make_shared<FrameClaim>(std::move(*claim));
            writer.push([&, output, held, path] {
                write_frame(*output, path, job, options, fault, csv, progress, written, warn);
            });
            ++pushed;
        }
        // Frames already rendered are written even when the loop stopped early: they are
        // complete, and the user's wait for them is not wasted.
        writer.finish();
        progress.finish();
    }
    summary.rendered = pushed - written.dropped;
    summary.skipped += written.dropped;
    summary.taken_by_others = static_cast<int>(taken.size());
    summary.left = static_cast<int>(pending.size() - next);
    if (summary.left == 0) summary.stop_signal = 0;  // stopped with nothing left to do
    summarise_written(written, summary);
}

}  // namespace

FrameLoopSummary render_job(const Job& job, const Sequence& sequence,
                            const FrameLoopOptions& options) {
    const Clock::time_point loop_start = Clock::now();
    const std::optional<FaultPoint> fault = fault_point_from_environment();
    const std::vector<int> job_frames = job_frame_list(job, sequence.duration_s());
    const std::vector<int> frames =
        options.shard ? shard_frames(job_frames, *options.shard) : job_frames;
    FrameLoopSummary summary;
    summary.frames = static_cast<int>(frames.size());
    summary.stats_path =
        options.shard
            ? (fs::path(job.output.dir) / shard_stats_name(job.output.stats, *options.shard))
                  .string()
            : stats_path(job);
    const Warn warn = [&](const std::string& line) {
        if (options.warnings) std::fprintf(options.warnings, "warning: %s\n", line.c_str());
    };

    StaleTemporaries stale;
    if (options.resume) stale = clear_stale_temporaries(job, job_frames, summary.stats_path, warn);
    const std::vector<int> todo = frames_to_render(job, frames, options);
    summary.skipped = static_cast<int>(frames.size() - todo.size());
    create_output_folders(job, todo);

    // The CSV keeps rows of frames that exist (a frame rendered again replaces its row); a
    // shard's CSV keeps only the shard's frames, so that shard files never overlap when merged.
    const std::set<int> frame_set(frames.begin(), frames.end());
    std::error_code ec;
    fs::create_directories(fs::path(summary.stats_path).parent_path(), ec);
    StatsCsv csv(summary.stats_path, [&](int f) {
        return (!options.shard || frame_set.count(f)) && fs::exists(frame_path(job, f));
    });
    for (const std::string& w : csv.warnings()) warn(w);
    // Frames a killed render left without their row or preview: before rendering, and again
    // after it, for a process that died beside this one.
    if (options.resume) complete_finished(job, frames, csv, options, warn, summary);
    if (!todo.empty())
        render_frames(job, sequence, options, todo, fault, csv, stale, warn, summary);
    if (options.resume && summary.stop_signal == 0)
        complete_finished(job, frames, csv, options, warn, summary);
    summary.total_s = ms_between(loop_start, Clock::now()) / 1e3;
    if (summary.rendered > 0) summary.mean_total_ms = summary.total_s * 1e3 / summary.rendered;
    if (!options.quiet) {
        std::fprintf(options.log, "%s", summary.text().c_str());
        std::fflush(options.log);
    }
    return summary;
}

std::vector<int> unfinished_frames(const Job& job, const std::vector<int>& frames) {
    std::vector<int> unfinished;
    for (const int f : frames) {
        const std::string path = frame_path(job, f);
        if (!fs::exists(path) || frame_is_claimed(path)) unfinished.push_back(f);
    }
    return unfinished;
}

}  // namespace reel
