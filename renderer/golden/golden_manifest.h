#pragma once
// golden.yaml, the manifest `reel golden record` writes beside a clip's golden frames and
// `reel golden check` reads: which job made them (and a hash of it), on which reel, device and
// builder, which frames, and the thresholds a check holds a new render to.

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/compare/image_difference.h"
#include "renderer/job/job.h"

namespace reel {

inline constexpr const char* kGoldenManifestName = "golden.yaml";

struct GoldenManifest {
    std::string reel_version;
    std::string recorded_utc;       // "2026-12-18T17:40:00Z"
    std::string job;                // the job file as given to record (informative)
    std::string job_hash;           // golden_job_hash() of the job and overrides recorded
    std::vector<std::string> sets;  // the --set overrides of the record; check applies them again
    FrameRange frames;              // the range recorded (end always set) ...
    std::vector<int> frame_list;    // ... and its frames
    std::string pattern;            // output.pattern of the frames in the folder
    std::string device;             // the OpenCL device that rendered them
    std::string builder;            // bvh.builder
    CompareThresholds thresholds;
};

// "fnv1a64:<16 hex digits>" over the job file's bytes and then each override followed by a
// newline: the same file and overrides give the same hash on any machine, whatever the path.
std::string golden_job_hash(const std::string& job_path, const std::vector<std::string>& sets);

// Writes the manifest through a temporary name, so a folder holds a whole manifest or none.
void write_golden_manifest(const std::string& path, const GoldenManifest& manifest);

// Throws Error naming the file (and line, for a bad value) when it is missing or malformed.
GoldenManifest read_golden_manifest(const std::string& path);

}  // namespace reel
