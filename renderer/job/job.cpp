#include "renderer/job/job.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <system_error>

#include "renderer/job/job_schema.h"
#include "renderer/job/yaml_reader.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using job_schema::all_paths;
using job_schema::find_section;
using job_schema::kLightKeys;
using job_schema::kTopKeys;

constexpr long long kMaxImageSide = 16384;

std::string resolve_path(const std::string& p, const fs::path& base) {
    fs::path path(p);
    if (path.is_relative()) path = base / path;
    return fs::absolute(path).lexically_normal().string();
}

// ---- Sections --------------------------------------------------------------------------------

class JobParser {
  public:
    JobParser(const YamlReader& r, const YAML::Node& root) : r_(r), root_(root) {}

    // The mapping `name` (checked against its keys), or an empty node when absent.
    YAML::Node section(const std::string& name) const {
        const YAML::Node node = root_[name];
        if (!node) return YAML::Node();
        r_.require_map(node, name);
        r_.check_keys(node, name, find_section(name)->keys, all_paths());
        return node;
    }

    void frames(FrameRange& f, MissingFrames& missing) const {
        const YAML::Node n = section("frames");
        if (!n) return;
        if (n["missing"])
            missing = r_.get_choice(n["missing"], "frames.missing", {"error", "hold"}) == "hold"
                          ? MissingFrames::hold
                          : MissingFrames::error;
        if (n["start"])
            f.start = static_cast<int>(r_.get_int(n["start"], "frames.start", 0, kMaxFrame));
        if (n["step"])
            f.step = static_cast<int>(r_.get_int(n["step"], "frames.step", 1, kMaxFrame));
        if (n["end"]) {
            f.end = static_cast<int>(r_.get_int(n["end"], "frames.end", 0, kMaxFrame));
            if (*f.end < f.start)
                r_.fail(n["end"], "frames.end",
                        "must be >= frames.start (" + std::to_string(f.start) + "), got " +
                            std::to_string(*f.end));
        }
    }

    void camera(JobCamera& c) const {
        const YAML::Node n = section("camera");
        if (!n) return;
        const bool pose = n["position"] || n["look_at"] || n["up"] || n["fov_y"];
        if (n["gltf"]) {
            if (pose)
                r_.fail(n["gltf"], "camera.gltf",
                        "camera.gltf picks the scene's camera; it cannot be combined with "
                        "position/look_at/up/fov_y");
            c.gltf = static_cast<int>(r_.get_int(n["gltf"], "camera.gltf", 0, 1 << 20));
            return;
        }
        if (!pose) return;
        if (!n["position"])
            r_.fail(n, "camera.position", "missing: an explicit camera needs a position");
        Camera cam;
        cam.position = r_.get_vec3(n["position"], "camera.position", -1e30, 1e30);
        if (n["look_at"]) cam.look_at = r_.get_vec3(n["look_at"], "camera.look_at", -1e30, 1e30);
        if (n["up"]) cam.up = r_.get_vec3(n["up"], "camera.up", -1e30, 1e30);
        if (n["fov_y"])
            cam.fov_y = static_cast<float>(r_.get_double(n["fov_y"], "camera.fov_y", 1, 179));
        const glm::vec3 view = cam.look_at - cam.position;
        if (!(glm::length(view) > 0.0f))
            r_.fail(n["look_at"] ? n["look_at"] : n["position"], "camera.look_at",
                    "must differ from camera.position");
        if (!(glm::length(glm::cross(view, cam.up)) >
              1e-6f * glm::length(view) * glm::length(cam.up)))
            r_.fail(n["up"] ? n["up"] : n, "camera.up",
                    "must be non-zero and not parallel to the view direction");
        c.pose = cam;
    }

    void image_and_render(RenderSettings& s) const {
        if (const YAML::Node n = section("image")) {
            if (n["width"])
                s.width = static_cast<int>(r_.get_int(n["width"], "image.width", 1, kMaxImageSide));
            if (n["height"])
                s.height =
                    static_cast<int>(r_.get_int(n["height"], "image.height", 1, kMaxImageSide));
            if (n["spp"]) s.spp = static_cast<int>(r_.get_int(n["spp"], "image.spp", 1, 4096));
        }
        if (const YAML::Node n = section("render")) {
            if (n["max_depth"])
                s.max_depth =
                    static_cast<int>(r_.get_int(n["max_depth"], "render.max_depth", 0, 64));
            if (n["background"])
                s.background = r_.get_vec3(n["background"], "render.background", 0, 1e9);
            if (n["ambient"])
                s.ambient =
                    static_cast<float>(r_.get_double(n["ambient"], "render.ambient", 0, 1e9));
        }
    }

    void lights(std::vector<Light>& out) const {
        const YAML::Node list = root_["lights"];
        if (!list) return;
        if (!list.IsSequence()) r_.fail(list, "lights", "expected a list of lights");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string key = "lights." + std::to_string(i);
            const YAML::Node n = list[i];
            r_.require_map(n, key);
            r_.check_keys(n, key, kLightKeys, {});
            Light light;
            const std::string type = n["type"] ? r_.get_choice(n["type"], key + ".type",
                                                               {"point", "spot", "directional"})
                                               : "point";
            light.type = type == "spot"          ? LightType::spot
                         : type == "directional" ? LightType::directional
                                                 : LightType::point;
            if (n["position"]) {
                if (light.type == LightType::directional)
                    r_.fail(n["position"], key + ".position",
                            "a directional light has no position (use direction)");
                light.position = r_.get_vec3(n["position"], key + ".position", -1e30, 1e30);
            }
            if (n["direction"]) {
                if (light.type == LightType::point)
                    r_.fail(n["direction"], key + ".direction",
                            "a point light has no direction (use type: spot)");
                const glm::vec3 d = r_.get_vec3(n["direction"], key + ".direction", -1e30, 1e30);
                if (!(glm::length(d) > 0.0f))
                    r_.fail(n["direction"], key + ".direction", "must be non-zero");
                light.direction = glm::normalize(d);
            }
            if (n["color"]) light.color = r_.get_vec3(n["color"], key + ".color", 0, 1e9);
            if (n["intensity"])
                light.intensity =
                    static_cast<float>(r_.get_double(n["intensity"], key + ".intensity", 0, 1e12));
            double inner = 0.0, outer = 45.0;  // degrees
            for (const char* cone : {"inner_cone", "outer_cone"}) {
                if (!n[cone]) continue;
                if (light.type != LightType::spot)
                    r_.fail(n[cone], key + "." + cone, "only a spot light has cone angles");
                (cone[0] == 'i' ? inner : outer) = r_.get_double(n[cone], key + "." + cone, 0, 90);
            }
            if (inner > outer)
                r_.fail(n["inner_cone"], key + ".inner_cone", "must not exceed outer_cone");
            light.inner_cone = static_cast<float>(inner * std::numbers::pi / 180.0);
            light.outer_cone = static_cast<float>(outer * std::numbers::pi / 180.0);
            out.push_back(light);
        }
    }

    void bvh(std::string& builder, BuildSettings& s) const {
        const YAML::Node n = section("bvh");
        if (!n) return;
        if (n["builder"]) {
            std::vector<std::string> names = frame_builder_names();
            names.push_back(kAutoBuilder);
            builder = r_.get_choice(n["builder"], "bvh.builder", names);
        }
        const long long lo = -(1LL << 31), hi = (1LL << 31) - 1;
        auto int_key = [&](const char* key, int& field) {
            if (n[key])
                field = static_cast<int>(r_.get_int(n[key], std::string("bvh.") + key, lo, hi));
        };
        auto float_key = [&](const char* key, float& field) {
            if (n[key])
                field = static_cast<float>(
                    r_.get_double(n[key], std::string("bvh.") + key, -1e30, 1e30));
        };
        int_key("bins", s.bins);
        int_key("top_bins", s.top_bins);
        int_key("top_bins_threshold", s.top_bins_threshold);
        int_key("leaf_size", s.leaf_size);
        int_key("max_leaf_size", s.max_leaf_size);
        float_key("k_traversal", s.k_traversal);
        float_key("k_intersect", s.k_intersect);
        int_key("large_threshold", s.large_threshold);
        int_key("small_threshold", s.small_threshold);
        int_key("max_depth", s.max_depth);
    }

    // output.movie: true or false, or a mapping of kMovieKeys (which turns the movie on).
    std::optional<MovieOutput> movie(const YAML::Node& n) const {
        const std::string key = "output.movie";
        if (!n.IsMap()) {
            if (!n.IsScalar())
                r_.fail(n, key,
                        "expected true, false or a mapping {mp4, gif, contact_sheet, every}");
            return r_.get_bool(n, key) ? std::optional<MovieOutput>(MovieOutput{}) : std::nullopt;
        }
        r_.check_keys(n, key, find_section(key)->keys, all_paths());
        MovieOutput m;
        if (n["mp4"]) m.mp4 = r_.get_bool(n["mp4"], key + ".mp4");
        if (n["gif"]) m.gif = r_.get_bool(n["gif"], key + ".gif");
        if (n["contact_sheet"])
            m.contact_sheet = r_.get_bool(n["contact_sheet"], key + ".contact_sheet");
        if (n["every"])
            m.every = static_cast<int>(r_.get_int(n["every"], key + ".every", 0, kMaxFrame));
        if (!m.mp4 && !m.gif && !m.contact_sheet)
            r_.fail(n, key,
                    "makes nothing: mp4, gif and contact_sheet are all false (movie: false "
                    "turns it off)");
        return m;
    }

  private:
    const YamlReader& r_;
    YAML::Node root_;
};

// BuildSettings::validate() names the key it rejects (Error::about_key: loc().key is
// "bvh.bins"); this puts the file location of that key in front of what was wrong. A key the
// job does not set (a default that another value makes invalid) points at the bvh section.
void validate_bvh(const BuildSettings& s, const YamlReader& r, const YAML::Node& root) {
    try {
        s.validate();
    } catch (const Error& e) {
        constexpr std::string_view kSection = "bvh.";
        const std::string& key = e.loc().key;
        const YAML::Node bvh = root["bvh"];
        if (key.rfind(kSection, 0) == 0) {
            const std::string field = key.substr(kSection.size());
            const YAML::Node node = bvh && bvh[field] ? bvh[field] : bvh ? bvh : root;
            r.fail(node, key, e.detail());
        }
        throw Error(r.loc(bvh ? bvh : root, "bvh"), e.what());
    }
}

Job parse_document(YAML::Node root, const std::string& path,
                   const std::vector<std::string>& overrides) {
    YamlReader r(path);
    if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) r.fail(root, "", "a job file is a mapping of keys (scene: ..., image: ...)");
    for (const std::string& text : overrides) job_schema::apply_override(root, text, r);
    r.check_keys(root, "", kTopKeys, all_paths());

    Job job;
    const fs::path job_dir = path.empty() ? fs::current_path() : fs::absolute(path).parent_path();
    job.path = path.empty() ? "" : fs::absolute(path).lexically_normal().string();
    auto base_for = [&](const std::string& key) {
        return r.override_of(key).empty() ? job_dir : fs::current_path();
    };

    const YAML::Node scene = root["scene"];
    if (!scene)
        throw Error(FileLoc{path, 0, 0, "scene"},
                    "missing required key 'scene' (a glTF/OBJ file or builtin:<name>)");
    job.scene = r.get_string(scene, "scene");
    job.scene_loc = r.loc(scene, "scene");
    if (job.scene.rfind("builtin:", 0) != 0) {
        job.scene = resolve_path(job.scene, base_for("scene"));
        const bool pattern = job.scene.find_first_of("%#") != std::string::npos;
        // The error_code overload: a path the file system rejects (a name longer than
        // NAME_MAX, found by reel_job_fuzzer) is an error in the job, not a filesystem_error.
        std::error_code ec;
        if (!pattern && !fs::is_regular_file(job.scene, ec)) {
            const bool missing = !ec || ec == std::errc::no_such_file_or_directory;
            r.fail(scene, "scene", (missing ? "no such file" : ec.message()) + ": " + job.scene);
        }
    }
    if (const YAML::Node n = root["animation"]) {
        if (YamlReader::is_int_literal(n))
            job.animation_index = static_cast<int>(r.get_int(n, "animation", 0, 1 << 20));
        else
            job.animation_name = r.get_string(n, "animation");
    }
    // Like `animation`: an integer literal is an index, anything else a name. Whether the
    // scene exists (and whether the file is glTF at all) is known only when it is opened.
    if (const YAML::Node n = root["gltf_scene"]) {
        if (YamlReader::is_int_literal(n))
            job.gltf_scene_index = static_cast<int>(r.get_int(n, "gltf_scene", 0, 1 << 20));
        else
            job.gltf_scene_name = r.get_string(n, "gltf_scene");
    }
    if (const YAML::Node n = root["fps"]) job.fps = r.get_double(n, "fps", 1e-3, 1e4);
    if (const YAML::Node n = root["textures"])
        job.broken_textures = r.get_choice(n, "textures", {"error", "skip-broken"}) == "skip-broken"
                                  ? BrokenTextures::skip
                                  : BrokenTextures::error;

    const JobParser p(r, root);
    p.frames(job.frames, job.missing_frames);
    p.camera(job.camera);
    p.image_and_render(job.render);
    p.lights(job.lights);
    p.bvh(job.builder, job.bvh);
    validate_bvh(job.bvh, r, root);
    if (const YAML::Node n = p.section("device")) {
        if (n["type"])
            job.device.type =
                parse_device_type(r.get_choice(n["type"], "device.type", {"gpu", "cpu", "any"}));
        // get_string refuses an empty text, so a set platform names something.
        if (n["platform"]) job.device.platform = r.get_string(n["platform"], "device.platform");
    }
    if (const YAML::Node n = p.section("output")) {
        if (n["dir"]) job.output.dir = r.get_string(n["dir"], "output.dir");
        if (n["pattern"]) {
            job.output.pattern = r.get_string(n["pattern"], "output.pattern");
            const std::string problem = frame_pattern_error(job.output.pattern);
            if (!problem.empty()) r.fail(n["pattern"], "output.pattern", problem);
        }
        if (n["stats"]) job.output.stats = r.get_string(n["stats"], "output.stats");
        if (n["half"]) job.output.half = r.get_bool(n["half"], "output.half");
        if (n["preview"]) job.output.preview = r.get_bool(n["preview"], "output.preview");
        if (n["movie"]) job.output.movie = p.movie(n["movie"]);
    }
    job.output.dir = resolve_path(job.output.dir, base_for("output.dir"));
    return job;
}

}  // namespace

Job parse_job(const std::string& yaml_text, const std::string& path,
              const std::vector<std::string>& overrides) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::Exception& e) {
        throw Error(FileLoc{path, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
    }
    return parse_document(root, path, overrides);
}

Job load_job(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(FileLoc{path}, "cannot open the job file");
    std::stringstream text;
    text << in.rdbuf();
    return parse_job(text.str(), path, overrides);
}

FrameRange parse_frame_range(const std::string& text, const std::string& source) {
    static const std::regex re(R"(^(\d{1,7})(?:-(\d{1,7}))?(?::(\d{1,7}))?$)");
    std::smatch m;
    const FileLoc loc{source};
    if (!std::regex_match(text, m, re))
        throw Error(loc, "expected A-B[:step] with frame numbers A <= B (got '" + text + "')");
    FrameRange range;
    range.start = std::stoi(m[1]);
    range.end = m[2].matched ? std::stoi(m[2]) : range.start;
    range.step = m[3].matched ? std::stoi(m[3]) : 1;
    if (*range.end < range.start)
        throw Error(loc, "the last frame must not come before the first (got '" + text + "')");
    if (range.step < 1) throw Error(loc, "the step must be at least 1 (got '" + text + "')");
    return range;
}

SequenceOptions sequence_options(const Job& job) {
    SequenceOptions options;
    // Index 0 is also the default: "" lets the sequence pick the first animation if any.
    options.animation = !job.animation_name.empty() ? job.animation_name
                        : job.animation_index != 0  ? std::to_string(job.animation_index)
                                                    : "";
    options.scene = !job.gltf_scene_name.empty() ? job.gltf_scene_name
                    : job.gltf_scene_index       ? std::to_string(*job.gltf_scene_index)
                                                 : "";
    options.camera = job.camera.gltf.value_or(-1);
    options.fps = job.fps;
    options.missing = job.missing_frames;
    options.broken_textures = job.broken_textures;
    return options;
}

std::string frame_list_text(const std::vector<int>& frames) {
    std::string s;
    for (const int f : frames) s += (s.empty() ? "" : ", ") + std::to_string(f);
    return s;
}

std::vector<int> job_frame_list(const Job& job, double duration_s) {
    int end = job.frames.start;
    if (job.frames.end) {
        end = *job.frames.end;
    } else if (duration_s > 0) {
        const long long count = std::max(1LL, std::llround(duration_s * job.fps));
        end = static_cast<int>(std::clamp<long long>(count - 1, job.frames.start, kMaxFrame));
    }
    std::vector<int> frames;
    for (long long f = job.frames.start; f <= end; f += job.frames.step)
        frames.push_back(static_cast<int>(f));
    return frames;
}

std::string frame_pattern_error(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        while (j < pattern.size() &&
               std::string_view("-+ #0").find(pattern[j]) != std::string_view::npos)
            ++j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
        if (j >= pattern.size() || pattern[j] != 'd' || j - i > 6)
            return "only %d conversions (e.g. %04d) and %% are allowed in '" + pattern + "'";
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        return "needs exactly one %d for the frame number (e.g. frame_%04d.exr), got " +
               std::to_string(conversions);
    std::string ext = fs::path(pattern).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".exr") return "must end in .exr (got '" + pattern + "')";
    return "";
}

std::string frame_path(const Job& job, int frame) {
    std::vector<char> buf(job.output.pattern.size() + 32);
    // The pattern was checked by frame_pattern_error(): one %d and %% escapes only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
    std::snprintf(buf.data(), buf.size(), job.output.pattern.c_str(), frame);
#pragma GCC diagnostic pop
    return (fs::path(job.output.dir) / buf.data()).string();
}

std::string stats_path(const Job& job) {
    return (fs::path(job.output.dir) / job.output.stats).string();
}

}  // namespace reel
