// --set key.path=value: overrides applied to the job document before validation.

#include <algorithm>
#include <sstream>

#include "kernels/host/error.h"
#include "renderer/job/job_schema.h"

namespace reel::job_schema {
namespace {

// Puts `value` at `parts` below `node`, creating mappings on the way (yaml-cpp handles bind on
// construction, so each level is a fresh handle into the same document).
void set_at(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
            const YAML::Node& value) {
    if (i + 1 == parts.size()) {
        node[parts[i]] = value;
        return;
    }
    // lights.<index>.<key>: an index into the list. A name below a list (output.movie.gif
    // where the file's output is a list) falls through: the mapping it makes is then rejected
    // by the schema, with the file's line.
    if (node.IsSequence() && YamlReader::is_int_literal(YAML::Node(parts[i]))) {
        set_at(node[std::stoul(parts[i])], parts, i + 1, value);
        return;
    }
    if (!node[parts[i]].IsMap() && !node[parts[i]].IsSequence())
        node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    set_at(node[parts[i]], parts, i + 1, value);
}

}  // namespace

void apply_override(YAML::Node& root, const std::string& text, YamlReader& reader) {
    const FileLoc loc{"--set " + text};
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw Error(loc, "expected key.path=value (e.g. image.width=320)");
    const std::string key = text.substr(0, eq), value_text = text.substr(eq + 1);
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);

    auto unknown = [&](const std::vector<std::string>& candidates) {
        const std::string hint = did_you_mean(key, all_paths());
        const std::string local = did_you_mean(parts.back(), candidates);
        throw Error(
            FileLoc{loc.path, 0, 0, key},
            "unknown key" + (hint.empty() ? local.empty() ? std::string() : " (" + local + ")"
                                          : " (" + hint + ")"));
    };
    const std::vector<std::string> top(std::begin(kTopKeys), std::end(kTopKeys));
    if (std::find(top.begin(), top.end(), parts[0]) == top.end()) unknown(top);
    if (parts[0] == "lights" && parts.size() > 1) {
        // lights.<index>.<key> edits a light of the file.
        const YAML::Node lights = root["lights"];
        const bool index_ok = parts.size() == 3 && YamlReader::is_int_literal(YAML::Node(parts[1]));
        if (!index_ok || !lights.IsSequence() || std::stoul(parts[1]) >= lights.size())
            throw Error(FileLoc{loc.path, 0, 0, key},
                        "lights.<index>.<key> needs an existing light (the file has " +
                            std::to_string(lights.IsSequence() ? lights.size() : 0) + ")");
        const std::vector<std::string> keys(std::begin(kLightKeys), std::end(kLightKeys));
        if (std::find(keys.begin(), keys.end(), parts[2]) == keys.end()) unknown(keys);
    } else if (parts.size() > 1) {
        // section.key, or section.mapping.key for a mapping inside a section (output.movie.gif).
        const std::string section_path =
            parts.size() == 3 ? parts[0] + "." + parts[1] : std::string(parts[0]);
        const Section* section = parts.size() <= 3 ? find_section(section_path) : nullptr;
        std::vector<std::string> keys;
        if (section) keys.assign(section->keys.begin(), section->keys.end());
        if (std::find(keys.begin(), keys.end(), parts.back()) == keys.end()) unknown(keys);
    }

    YAML::Node value;
    if (!value_text.empty() && (value_text[0] == '[' || value_text[0] == '{')) {
        try {
            value = YAML::Load(value_text);
        } catch (const YAML::Exception& e) {
            throw Error(FileLoc{loc.path, 0, 0, key}, "not valid YAML: " + e.msg);
        }
    } else {
        value = YAML::Node(value_text);  // a plain scalar; the schema gives it its type
    }
    set_at(root, parts, 0, value);
    reader.add_override(key, text);
}

}  // namespace reel::job_schema
