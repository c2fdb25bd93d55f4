#pragma once
// Strict, typed reads from a yaml-cpp document with errors that carry a FileLoc: the file, the
// 1-based line and column of the offending node and its key path ("image.width"). Values that
// came from a `--set` override are located at that override instead of the file. The job
// parser (job.cpp) is built on this; nothing here knows the job schema.

#include <yaml-cpp/yaml.h>

#include <glm/glm.hpp>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "kernels/host/error.h"

namespace reel {

class YamlReader {
  public:
    explicit YamlReader(std::string path) : path_(std::move(path)) {}

    // Records that `key` (and everything below it) came from `--set <text>`.
    void add_override(const std::string& key, const std::string& text) { overrides_[key] = text; }
    // The override text that set `key` or one of its parents, or "" when it is the file's.
    std::string override_of(const std::string& key) const;

    // Where `node` is: the file with the node's line and column, or the --set that set it.
    FileLoc loc(const YAML::Node& node, const std::string& key) const;
    [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                           const std::string& message) const;

    // Throws for any key of `map` not in `allowed`, suggesting the nearest allowed key (edit
    // distance) or, failing that, a key of the same name elsewhere in `all_paths`.
    void check_keys(const YAML::Node& map, const std::string& prefix,
                    std::span<const char* const> allowed,
                    std::span<const std::string> all_paths) const;
    void require_map(const YAML::Node& node, const std::string& key) const;

    // Typed values; a plain scalar is required for numbers and booleans (a quoted "640" is a
    // string, not an integer). Ranges are inclusive.
    long long get_int(const YAML::Node& node, const std::string& key, long long lo,
                      long long hi) const;
    double get_double(const YAML::Node& node, const std::string& key, double lo,
                      double hi) const;  // finite
    bool get_bool(const YAML::Node& node, const std::string& key) const;
    std::string get_string(const YAML::Node& node, const std::string& key) const;  // non-empty
    std::string get_choice(const YAML::Node& node, const std::string& key,
                           const std::vector<std::string>& choices) const;
    glm::vec3 get_vec3(const YAML::Node& node, const std::string& key, double lo, double hi) const;

    // Whether a scalar is an integer literal (for keys that take an index or a name).
    static bool is_int_literal(const YAML::Node& node);

    const std::string& path() const { return path_; }

  private:
    std::string path_;
    std::map<std::string, std::string> overrides_;
};

// Levenshtein distance (insertions, deletions, substitutions), for suggestions.
int edit_distance(const std::string& a, const std::string& b);

// "did you mean 'x'?" text for `word` among `candidates`, or "" when none is near.
std::string did_you_mean(const std::string& word, std::span<const std::string> candidates);

}  // namespace reel
