#include "renderer/job/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

namespace reel {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// What a node is, for "expected X, got Y" messages.
std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map:
            return "a mapping";
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Scalar:
            return node.Tag() == "!" ? "the quoted string \"" + node.Scalar() + "\""
                                     : "'" + node.Scalar() + "'";
        default:
            return "no value";
    }
}

// A plain (unquoted) scalar: numbers and booleans must be written as such.
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::string format_number(double v) {
    char buf[48];
    // Whole numbers as integers ("1000000000", not "1e+09"), others in short form.
    if (v == std::floor(v) && std::abs(v) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

}  // namespace

int edit_distance(const std::string& a, const std::string& b) {
    std::vector<int> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const int substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
        }
    }
    return row[b.size()];
}

std::string did_you_mean(const std::string& word, std::span<const std::string> candidates) {
    // Short keys tolerate one typo, longer ones two (a transposition counts two).
    const int limit = word.size() <= 3 ? 1 : 2;
    const std::string* best = nullptr;
    int best_distance = limit + 1;
    for (const std::string& c : candidates) {
        const int d = edit_distance(lower(word), lower(c));
        if (d < best_distance) {
            best = &c;
            best_distance = d;
        }
    }
    return best ? "did you mean '" + *best + "'?" : "";
}

std::string YamlReader::override_of(const std::string& key) const {
    // The key itself or any parent ("camera" for "camera.position.0").
    std::string prefix = key;
    while (true) {
        const auto it = overrides_.find(prefix);
        if (it != overrides_.end()) return it->second;
        const std::size_t dot = prefix.rfind('.');
        if (dot == std::string::npos) return "";
        prefix.resize(dot);
    }
}

FileLoc YamlReader::loc(const YAML::Node& node, const std::string& key) const {
    const std::string text = override_of(key);
    if (!text.empty()) return FileLoc{"--set " + text, 0, 0, key};
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return FileLoc{path_, 0, 0, key};
    return FileLoc{path_, mark.line + 1, mark.column + 1, key};
}

void YamlReader::fail(const YAML::Node& node, const std::string& key,
                      const std::string& message) const {
    throw Error(loc(node, key), message);
}

void YamlReader::require_map(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(node, key, "expected a mapping of keys, got " + describe(node));
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& prefix,
                            std::span<const char* const> allowed,
                            std::span<const std::string> all_paths) const {
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
        const YAML::Node key_node = it->first;
        const std::string name = key_node.IsScalar() ? key_node.Scalar() : "?";
        const std::string key = prefix.empty() ? name : prefix + "." + name;
        if (!key_node.IsScalar()) fail(key_node, key, "keys must be plain names");
        if (!seen.insert(name).second) fail(key_node, key, "key given twice");
        if (std::find(names.begin(), names.end(), name) != names.end()) continue;
        std::string hint = did_you_mean(name, names);
        if (hint.empty()) {
            // "width" at the top level: point at "image.width".
            for (const std::string& p : all_paths) {
                const std::size_t dot = p.rfind('.');
                if (p != key && p.substr(dot == std::string::npos ? 0 : dot + 1) == name) {
                    hint = "did you mean '" + p + "'?";
                    break;
                }
            }
        }
        if (hint.empty()) {
            hint = "known keys here: ";
            for (std::size_t i = 0; i < names.size(); ++i) hint += (i ? ", " : "") + names[i];
        }
        fail(key_node, key, "unknown key '" + name + "' (" + hint + ")");
    }
}

long long YamlReader::get_int(const YAML::Node& node, const std::string& key, long long lo,
                              long long hi) const {
    long long value = 0;
    bool ok = is_int_literal(node);
    if (ok) {
        std::string s = node.Scalar();
        if (s[0] == '+') s.erase(0, 1);
        ok = std::from_chars(s.data(), s.data() + s.size(), value).ec == std::errc{};
    }
    if (!ok) fail(node, key, "expected an integer, got " + describe(node));
    if (value < lo || value > hi)
        fail(node, key,
             "must be " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " +
                 std::to_string(value) + ")");
    return value;
}

double YamlReader::get_double(const YAML::Node& node, const std::string& key, double lo,
                              double hi) const {
    double value = 0;
    bool ok = is_plain_scalar(node) && !node.Scalar().empty();
    if (ok) {
        std::string s = node.Scalar();
        if (s[0] == '+') s.erase(0, 1);
        const char* end = s.data() + s.size();
        const auto result = std::from_chars(s.data(), end, value);
        ok = result.ec == std::errc{} && result.ptr == end && std::isfinite(value);
    }
    if (!ok) fail(node, key, "expected a finite number, got " + describe(node));
    if (value < lo || value > hi)
        fail(node, key,
             "must be " + format_number(lo) + ".." + format_number(hi) + " (got " +
                 format_number(value) + ")");
    return value;
}

bool YamlReader::get_bool(const YAML::Node& node, const std::string& key) const {
    if (is_plain_scalar(node)) {
        const std::string s = lower(node.Scalar());
        if (s == "true" || s == "yes" || s == "on") return true;
        if (s == "false" || s == "no" || s == "off") return false;
    }
    fail(node, key, "expected true or false, got " + describe(node));
}

std::string YamlReader::get_string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty())
        fail(node, key, "expected a non-empty string, got " + describe(node));
    return node.Scalar();
}

std::string YamlReader::get_choice(const YAML::Node& node, const std::string& key,
                                   const std::vector<std::string>& choices) const {
    const std::string value = node.IsScalar() ? node.Scalar() : "";
    if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + choices[i];
    const std::string hint = did_you_mean(value, choices);
    fail(node, key,
         "must be one of " + list + " (got " + describe(node) + ")" +
             (hint.empty() ? "" : "; " + hint));
}

glm::vec3 YamlReader::get_vec3(const YAML::Node& node, const std::string& key, double lo,
                               double hi) const {
    if (!node.IsSequence() || node.size() != 3)
        fail(node, key, "expected a list of 3 numbers [x, y, z], got " + describe(node));
    glm::vec3 v;
    for (int i = 0; i < 3; ++i)
        v[i] = static_cast<float>(get_double(node[i], key + "." + std::to_string(i), lo, hi));
    return v;
}

bool YamlReader::is_int_literal(const YAML::Node& node) {
    if (!is_plain_scalar(node)) return false;
    const std::string& s = node.Scalar();
    const std::size_t first = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    return s.size() > first &&
           std::all_of(s.begin() + first, s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace reel
