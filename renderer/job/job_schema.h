#pragma once
// The job file's schema, shared by the parser (job.cpp) and the --set overrides
// (job_overrides.cpp): which keys each mapping allows, and every key path for suggestions.
// Internal to renderer/; the public interface is job.h.

#include <yaml-cpp/yaml.h>

#include <span>
#include <string>
#include <vector>

#include "renderer/job/yaml_reader.h"

namespace reel::job_schema {

// The schema: the keys allowed in each mapping. `lights` is a list of kLightKeys maps.
inline constexpr const char* kTopKeys[] = {
    "scene", "animation", "gltf_scene", "frames", "fps",    "textures", "camera",
    "image", "render",    "lights",     "bvh",    "device", "output"};
inline constexpr const char* kFrameKeys[] = {"start", "end", "step", "missing"};
inline constexpr const char* kCameraKeys[] = {"gltf", "position", "look_at", "up", "fov_y"};
inline constexpr const char* kImageKeys[] = {"width", "height", "spp"};
inline constexpr const char* kRenderKeys[] = {"max_depth", "background", "ambient"};
inline constexpr const char* kLightKeys[] = {"type",      "position",   "direction", "color",
                                             "intensity", "inner_cone", "outer_cone"};
inline constexpr const char* kBvhKeys[] = {
    "builder",       "bins",        "top_bins",    "top_bins_threshold", "leaf_size",
    "max_leaf_size", "k_traversal", "k_intersect", "large_threshold",    "small_threshold",
    "max_depth"};
inline constexpr const char* kDeviceKeys[] = {"type", "platform"};
inline constexpr const char* kOutputKeys[] = {"dir",  "pattern", "stats",
                                              "half", "preview", "movie"};
// output.movie, when it is a mapping rather than true/false.
inline constexpr const char* kMovieKeys[] = {"mp4", "gif", "contact_sheet", "every"};

// A mapping of the schema by its key path: a top-level section ("image") or a mapping inside
// one ("output.movie").
struct Section {
    const char* name;
    std::span<const char* const> keys;
};
inline constexpr Section kSections[] = {{"frames", kFrameKeys},  {"camera", kCameraKeys},
                                        {"image", kImageKeys},   {"render", kRenderKeys},
                                        {"bvh", kBvhKeys},       {"device", kDeviceKeys},
                                        {"output", kOutputKeys}, {"output.movie", kMovieKeys}};

inline const Section* find_section(const std::string& name) {
    for (const Section& s : kSections)
        if (name == s.name) return &s;
    return nullptr;
}

// Every key path of the schema ("scene", "image.width", "output.movie", "output.movie.gif",
// ...), for suggestions.
inline const std::vector<std::string>& all_paths() {
    static const std::vector<std::string> paths = [] {
        std::vector<std::string> p;
        for (const char* top : kTopKeys) {
            const Section* s = find_section(top);
            if (!s) p.push_back(top);
            for (const char* key : s ? s->keys : std::span<const char* const>{}) {
                const std::string path = std::string(top) + "." + key;
                p.push_back(path);
                if (const Section* inner = find_section(path))
                    for (const char* inner_key : inner->keys) p.push_back(path + "." + inner_key);
            }
        }
        return p;
    }();
    return paths;
}

// Applies one "key.path=value" override to the document before it is validated, recording in
// `reader` that the key came from --set (so errors point at the override). The key path must
// exist in the schema ("lights.<index>.<key>" for a light of the file); the value is a YAML
// flow collection when it starts with [ or {, else a plain scalar typed later by the schema.
void apply_override(YAML::Node& root, const std::string& text, YamlReader& reader);

}  // namespace reel::job_schema
