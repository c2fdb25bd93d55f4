#include "renderer/golden/golden_manifest.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/job/yaml_reader.h"
#include "renderer/util/temporary_file.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

constexpr std::array kManifestKeys = {"reel_version", "recorded_utc", "job",     "job_hash",
                                      "sets",         "frames",       "pattern", "device",
                                      "builder",      "thresholds"};
constexpr std::array kFrameKeys = {"start", "end", "step", "list"};
constexpr std::array kThresholdKeys = {
    "pixel_threshold", "max_pixel_fraction",      "max_abs",      "max_rmse",
    "min_psnr",        "max_perceptual_fraction", "max_nonfinite"};

std::uint64_t fnv1a(std::uint64_t hash, const std::string& bytes) {
    for (const unsigned char c : bytes) hash = (hash ^ c) * 0x100000001b3ull;
    return hash;
}

void emit_optional(YAML::Emitter& out, const char* key, const std::optional<double>& value) {
    out << YAML::Key << key << YAML::Value;
    if (value)
        out << *value;
    else
        out << YAML::Null;
}

std::optional<double> read_optional(const YamlReader& r, const YAML::Node& node,
                                    const std::string& key, double lo, double hi) {
    if (!node || node.IsNull()) return std::nullopt;
    return r.get_double(node, key, lo, hi);
}

}  // namespace

std::string golden_job_hash(const std::string& job_path, const std::vector<std::string>& sets) {
    std::ifstream in(job_path, std::ios::binary);
    if (!in) throw Error(job_path + ": cannot read the job file");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint64_t hash = fnv1a(0xcbf29ce484222325ull, bytes);
    for (const std::string& s : sets) hash = fnv1a(hash, s + "\n");
    char text[32];
    std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
    return text;
}

void write_golden_manifest(const std::string& path, const GoldenManifest& m) {
    YAML::Emitter out;
    out.SetDoublePrecision(9);
    out << YAML::Comment(
               "reel golden manifest: written by `reel golden record`, read by "
               "`reel golden check`")
        << YAML::Newline;
    out << YAML::BeginMap;
    out << YAML::Key << "reel_version" << YAML::Value << m.reel_version;
    out << YAML::Key << "recorded_utc" << YAML::Value << m.recorded_utc;
    out << YAML::Key << "job" << YAML::Value << m.job;
    out << YAML::Key << "job_hash" << YAML::Value << m.job_hash;
    out << YAML::Key << "sets" << YAML::Value << YAML::Flow << m.sets;
    out << YAML::Key << "frames" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "start" << YAML::Value << m.frames.start;
    out << YAML::Key << "end" << YAML::Value << m.frames.end.value_or(m.frames.start);
    out << YAML::Key << "step" << YAML::Value << m.frames.step;
    out << YAML::Key << "list" << YAML::Value << YAML::Flow << m.frame_list;
    out << YAML::EndMap;
    out << YAML::Key << "pattern" << YAML::Value << m.pattern;
    out << YAML::Key << "device" << YAML::Value << m.device;
    out << YAML::Key << "builder" << YAML::Value << m.builder;
    const CompareThresholds& t = m.thresholds;
    out << YAML::Key << "thresholds" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "pixel_threshold" << YAML::Value << t.pixel_threshold;
    emit_optional(out, "max_pixel_fraction", t.max_pixel_fraction);
    emit_optional(out, "max_abs", t.max_abs);
    emit_optional(out, "max_rmse", t.max_rmse);
    emit_optional(out, "min_psnr", t.min_psnr);
    emit_optional(out, "max_perceptual_fraction", t.max_perceptual_fraction);
    out << YAML::Key << "max_nonfinite" << YAML::Value << t.max_nonfinite;
    out << YAML::EndMap << YAML::EndMap;

    TemporaryFile temporary(path);  // removed unless renamed into place
    {
        std::ofstream file(temporary.path(), std::ios::binary);
        file << out.c_str() << "\n";
        if (!file.flush()) throw Error(path + ": cannot write the golden manifest");
    }
    temporary.commit();
}

GoldenManifest read_golden_manifest(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(path +
                    ": no golden manifest; record the goldens first with `reel golden "
                    "record JOB.yaml " +
                    fs::path(path).parent_path().string() + "`");
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw Error(FileLoc(path, e.mark.line + 1, e.mark.column + 1), "not valid YAML: " + e.msg);
    }
    const YamlReader r(path);
    r.require_map(root, "");
    const std::vector<std::string> all_paths;
    r.check_keys(root, "", kManifestKeys, all_paths);
    for (const char* key : {"reel_version", "job_hash", "frames", "pattern", "thresholds"})
        if (!root[key]) throw Error(FileLoc(path, 1, 0, key), "missing");
    GoldenManifest m;
    m.reel_version = r.get_string(root["reel_version"], "reel_version");
    if (root["recorded_utc"]) m.recorded_utc = r.get_string(root["recorded_utc"], "recorded_utc");
    if (root["job"]) m.job = r.get_string(root["job"], "job");
    m.job_hash = r.get_string(root["job_hash"], "job_hash");
    if (const YAML::Node sets = root["sets"]) {
        if (!sets.IsSequence()) r.fail(sets, "sets", "must be a list of key=value strings");
        for (std::size_t i = 0; i < sets.size(); ++i)
            m.sets.push_back(r.get_string(sets[i], "sets"));
    }
    const YAML::Node frames = root["frames"];
    r.require_map(frames, "frames");
    r.check_keys(frames, "frames", kFrameKeys, all_paths);
    for (const char* key : {"start", "end", "step", "list"})
        if (!frames[key]) r.fail(frames, std::string("frames.") + key, "missing");
    const long long max_frame = kMaxFrame;  // as in a job: bounds the frame list
    m.frames.start = static_cast<int>(r.get_int(frames["start"], "frames.start", 0, max_frame));
    m.frames.end =
        static_cast<int>(r.get_int(frames["end"], "frames.end", m.frames.start, max_frame));
    m.frames.step = static_cast<int>(r.get_int(frames["step"], "frames.step", 1, max_frame));
    const YAML::Node list = frames["list"];
    if (!list.IsSequence() || list.size() == 0)
        r.fail(list, "frames.list", "must be a non-empty list of frame numbers");
    for (std::size_t i = 0; i < list.size(); ++i)
        m.frame_list.push_back(static_cast<int>(r.get_int(list[i], "frames.list", 0, max_frame)));
    // The list is what the range renders: a hand-edited one that disagrees is refused rather
    // than half believed.
    std::vector<int> expected;
    for (int f = m.frames.start; f <= *m.frames.end; f += m.frames.step) expected.push_back(f);
    if (m.frame_list != expected)
        r.fail(list, "frames.list",
               "does not match start " + std::to_string(m.frames.start) + ", end " +
                   std::to_string(*m.frames.end) + ", step " + std::to_string(m.frames.step));
    m.pattern = r.get_string(root["pattern"], "pattern");
    const std::string pattern_problem = frame_pattern_error(m.pattern);
    if (!pattern_problem.empty()) r.fail(root["pattern"], "pattern", pattern_problem);
    if (root["device"]) m.device = r.get_string(root["device"], "device");
    if (root["builder"]) m.builder = r.get_string(root["builder"], "builder");

    const YAML::Node t = root["thresholds"];
    r.require_map(t, "thresholds");
    r.check_keys(t, "thresholds", kThresholdKeys, all_paths);
    // Every limit is written, null when unchecked; a missing one is a damaged manifest, not
    // "no limit", which would let any drift pass.
    for (const char* key : kThresholdKeys)
        if (!t[key]) r.fail(t, std::string("thresholds.") + key, "missing (null: not checked)");
    const double inf = std::numeric_limits<double>::max();
    m.thresholds.pixel_threshold =
        r.get_double(t["pixel_threshold"], "thresholds.pixel_threshold", 0, inf);
    m.thresholds.max_pixel_fraction =
        read_optional(r, t["max_pixel_fraction"], "thresholds.max_pixel_fraction", 0, 1);
    m.thresholds.max_abs = read_optional(r, t["max_abs"], "thresholds.max_abs", 0, inf);
    m.thresholds.max_rmse = read_optional(r, t["max_rmse"], "thresholds.max_rmse", 0, inf);
    m.thresholds.min_psnr = read_optional(r, t["min_psnr"], "thresholds.min_psnr", -inf, inf);
    m.thresholds.max_perceptual_fraction =
        read_optional(r, t["max_perceptual_fraction"], "thresholds.max_perceptual_fraction", 0, 1);
    m.thresholds.max_nonfinite = static_cast<std::size_t>(r.get_int(
        t["max_nonfinite"], "thresholds.max_nonfinite", 0, std::numeric_limits<long long>::max()));
    return m;
}

}  // namespace reel
