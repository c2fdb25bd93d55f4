#pragma once
// Golden-image tests of a user's own clip: `reel golden record JOB.yaml DIR` renders the job's
// frames into DIR with a manifest (golden_manifest.h); `reel golden check JOB.yaml DIR` renders
// them again into a scratch folder and compares each frame with its golden under the
// manifest's thresholds (renderer/compare/), naming the frames that drift. The check applies
// the record's --set overrides again, then its own, so a changed setting (another builder, a
// new device, a scene edit) is checked against what was recorded.

#include <atomic>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "renderer/compare/comparison.h"
#include "renderer/golden/golden_manifest.h"

namespace reel {

// What a golden record holds a later render to unless told otherwise: the bar of reel's own
// golden suite (tests/golden): at most 0.1% of the pixels off by more than 0.01, none by more
// than 0.1, no NaN or Inf. Same-machine renders are byte-identical; the margin is for another
// device, CPU or compiler rounding a math built-in differently.
CompareThresholds default_golden_thresholds();

struct GoldenRecordOptions {
    std::string job;
    std::string dir;
    std::string frames;             // "A-B[:step]", replacing the job's range; "" the job's
    std::vector<std::string> sets;  // --set overrides
    ThresholdOverrides thresholds;  // over default_golden_thresholds()
    bool overwrite = false;         // record again over an earlier record in `dir`
    // Checked before each frame (interrupt.h); a stop ends the record with an Error and leaves
    // `dir` as it was. Null: never stops.
    const std::atomic<int>* stop = nullptr;
    bool quiet = false;
    bool tty = false;
    std::FILE* log = stdout;
    // "warning: ..." lines, as `reel render` prints them: the scene's (each once), the device
    // fallback. Null: none.
    std::FILE* warnings = stderr;
};

struct GoldenRecordResult {
    GoldenManifest manifest;
    std::string manifest_path;
};

// Renders and writes the manifest last, so a folder with a manifest holds all its frames.
// Throws Error, before rendering, when `dir` holds goldens already (unless overwrite), and
// for everything `reel render` refuses.
GoldenRecordResult record_goldens(const GoldenRecordOptions& options);

struct GoldenCheckOptions {
    std::string job;
    std::string dir;
    std::string frames;  // "" the recorded frames; else a range whose frames must be recorded
    std::vector<std::string> sets;  // applied after the recorded ones
    ThresholdOverrides thresholds;  // over the manifest's
    std::string out;                // the fresh render's folder; "" a scratch folder of its own
    // Difference images of every frame into this folder; "" those of the drifting frames only,
    // into <render folder>/diff.
    std::string diff_dir;
    bool keep = false;                       // keep the render folder when the check passes
    const std::atomic<int>* stop = nullptr;  // as for record
    bool quiet = false;
    bool tty = false;
    std::FILE* log = stdout;
    std::FILE* warnings = stderr;  // as for record
};

struct GoldenCheckResult {
    GoldenManifest manifest;
    Comparison comparison;  // A: the fresh render, B: the goldens
    std::string render_dir;
    bool render_kept = false;
    // What differs between the record and this check besides pixels: the job or its overrides,
    // reel's version, the device, the builder (one sentence each).
    std::vector<std::string> notes;
};

GoldenCheckResult check_goldens(const GoldenCheckOptions& options);

}  // namespace reel
