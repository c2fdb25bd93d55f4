#pragma once
// The "builtin:<name>[:key=value,...]" specs: the catalogue of procedural meshes, their keys
// with defaults and ranges, and strict parsing. The geometry itself is in procedural_meshes.h.

#include <string>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

// One key of a builtin mesh, for --help and error messages.
struct BuiltinKey {
    std::string name;
    double default_value = 0.0;
    double min_value = 0.0;
    double max_value = 0.0;
    bool integer = false;  // integer-valued (exponent notation such as 1e5 is accepted)
    std::string help;
};

struct BuiltinMeshInfo {
    std::string name;       // "sphere-field"
    std::string help;       // one line
    bool animated = false;  // whether the triangles depend on time
    std::vector<BuiltinKey> keys;
};

// The catalogue, in a fixed order.
const std::vector<BuiltinMeshInfo>& builtin_meshes();

// Parsed "builtin:..." spec: the mesh and the value of every key (defaults filled in).
struct BuiltinSpec {
    std::string name;
    std::vector<std::pair<std::string, double>> values;  // in the catalogue's key order
    double value(const std::string& key) const;
};

// Parses "builtin:<name>[:key=value,...]". Unknown names, unknown or repeated keys, values
// that are not numbers, not integers where required or out of range are reel::Errors such as
// "builtin:sphere-field: unknown key 'x' (keys: n, seed)".
BuiltinSpec parse_builtin_spec(const std::string& spec);

// The triangles of a parsed builtin at time_s seconds (static builtins ignore the time).
std::vector<Triangle> builtin_triangles(const BuiltinSpec& spec, double time_s);

// Multi-line help: one "name[:key=default,...]  help" line per builtin.
std::string builtin_meshes_help();

}  // namespace reel
