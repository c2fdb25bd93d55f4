#include "sequences/builtin_meshes.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "kernels/host/error.h"
#include "sequences/procedural_meshes.h"

namespace reel {
namespace {

constexpr double kMaxTriangles = 50'000'000;  // 2.4 GB of triangles
constexpr const char* kPrefix = "builtin:";

using Generator = std::vector<Triangle> (*)(const BuiltinSpec&, double time_s);

struct Entry {
    BuiltinMeshInfo info;
    Generator make;
};

BuiltinKey n_key(double default_value, double min_value = 1) {
    return {"n", default_value, min_value, kMaxTriangles, true, "triangle count"};
}
BuiltinKey seed_key() { return {"seed", 1, 0, 4294967295.0, true, "random seed"}; }

std::uint32_t u32_value(const BuiltinSpec& spec, const std::string& key) {
    return static_cast<std::uint32_t>(spec.value(key));
}

const std::vector<Entry>& entries() {
    static const std::vector<Entry> table = {
        {{"sphere-field",
          "small spheres of varied radii in a box (the BVH benchmark scene)",
          false,
          {n_key(100000, 12), seed_key()}},
         [](const BuiltinSpec& s, double) {
             return sphere_field_mesh({u32_value(s, "n"), u32_value(s, "seed")});
         }},
        {{"wave", "a grid deformed by travelling sine waves", true, {n_key(20000)}},
         [](const BuiltinSpec& s, double t) { return wave_mesh({u32_value(s, "n")}, t); }},
        {{"explode",
          "a sphere whose triangles fly apart; bounds grow by scale_growth per second",
          true,
          {n_key(20000), {"scale_growth", 1e6, 1.0, 1e15, false, "bounds growth factor over 1 s"}}},
         [](const BuiltinSpec& s, double t) {
             return explode_mesh({u32_value(s, "n"), s.value("scale_growth")}, t);
         }},
        {{"one-point", "n triangles with all vertices at one point", false, {n_key(1000)}},
         [](const BuiltinSpec& s, double) { return one_point_mesh(u32_value(s, "n")); }},
        {{"identical", "n copies of one triangle", false, {n_key(1000)}},
         [](const BuiltinSpec& s, double) { return identical_mesh(u32_value(s, "n")); }},
        {{"coplanar", "n triangles in the plane z = 0", false, {n_key(10000), seed_key()}},
         [](const BuiltinSpec& s, double) {
             return coplanar_mesh(u32_value(s, "n"), u32_value(s, "seed"));
         }},
        {{"slivers", "long thin needles", false, {n_key(10000), seed_key()}},
         [](const BuiltinSpec& s, double) {
             return slivers_mesh(u32_value(s, "n"), u32_value(s, "seed"));
         }},
        {{"far",
          "a unit sphere far from the origin",
          false,
          {n_key(10000), {"distance", 1e6, 0.0, 1e12, false, "distance of the centre"}}},
         [](const BuiltinSpec& s, double) {
             return far_mesh(u32_value(s, "n"), s.value("distance"));
         }},
        {{"tiny",
          "the unit sphere scaled down",
          false,
          {n_key(10000), {"scale", 1e-4, 1e-20, 1.0, false, "radius"}}},
         [](const BuiltinSpec& s, double) {
             return tiny_mesh(u32_value(s, "n"), s.value("scale"));
         }},
        {{"mixed-scale",
          "triangles of size ~1e7 and ~1e-7 together",
          false,
          {n_key(10000), seed_key()}},
         [](const BuiltinSpec& s, double) {
             return mixed_scale_mesh(u32_value(s, "n"), u32_value(s, "seed"));
         }},
        {{"degenerate-mix", "a sphere with zero-area triangles mixed in", false, {n_key(10000)}},
         [](const BuiltinSpec& s, double) { return degenerate_mix_mesh(u32_value(s, "n")); }},
    };
    return table;
}

const Entry* find_entry(const std::string& name) {
    for (const Entry& e : entries()) {
        if (e.info.name == name) return &e;
    }
    return nullptr;
}

std::string format_number(double v, bool integer) {
    char buf[64];
    if (integer) {
        std::snprintf(buf, sizeof buf, "%.0f", v);
    } else {
        std::snprintf(buf, sizeof buf, "%g", v);
    }
    return buf;
}

std::string join_names(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

std::string key_list(const BuiltinMeshInfo& info) {
    std::vector<std::string> names;
    for (const BuiltinKey& k : info.keys) names.push_back(k.name);
    return join_names(names);
}

double parse_value(const FileLoc& loc, const BuiltinKey& key, const std::string& text) {
    double v = 0.0;
    const char* first = text.data();
    const char* last = first + text.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    const bool number = !text.empty() && ec == std::errc() && end == last && std::isfinite(v);
    const bool integral = !key.integer || std::floor(v) == v;
    if (!number || !integral || v < key.min_value || v > key.max_value) {
        throw Error(loc, "bad value '" + text + "' for key '" + key.name + "' (expected " +
                             (key.integer ? "an integer" : "a number") + " in " +
                             format_number(key.min_value, key.integer) + ".." +
                             format_number(key.max_value, key.integer) + ")");
    }
    return v;
}

}  // namespace

const std::vector<BuiltinMeshInfo>& builtin_meshes() {
    static const std::vector<BuiltinMeshInfo> infos = [] {
        std::vector<BuiltinMeshInfo> v;
        for (const Entry& e : entries()) v.push_back(e.info);
        return v;
    }();
    return infos;
}

double BuiltinSpec::value(const std::string& key) const {
    for (const auto& [k, v] : values) {
        if (k == key) return v;
    }
    throw InternalError("internal error: builtin:" + name + " has no key '" + key + "'");
}

BuiltinSpec parse_builtin_spec(const std::string& spec) {
    if (spec.rfind(kPrefix, 0) != 0) {
        throw InternalError("internal error: not a builtin spec: '" + spec + "'");
    }
    const std::string rest = spec.substr(std::string(kPrefix).size());
    const std::size_t colon = rest.find(':');
    const std::string name = rest.substr(0, colon);
    const Entry* entry = find_entry(name);
    if (entry == nullptr) {
        std::vector<std::string> names;
        for (const BuiltinMeshInfo& info : builtin_meshes()) names.push_back(info.name);
        const std::string list = " (builtins: " + join_names(names) + ")";
        if (name.empty()) throw Error("builtin: missing mesh name" + list);
        throw Error(FileLoc{kPrefix + name}, "unknown builtin mesh '" + name + "'" + list);
    }
    const FileLoc loc{kPrefix + name};
    BuiltinSpec out{name, {}};
    std::vector<bool> given(entry->info.keys.size(), false);
    for (const BuiltinKey& k : entry->info.keys) out.values.emplace_back(k.name, k.default_value);

    if (colon != std::string::npos) {
        const std::string list = rest.substr(colon + 1);
        std::size_t pos = 0;
        while (true) {
            const std::size_t comma = list.find(',', pos);
            const std::string item = list.substr(pos, comma - pos);
            const std::size_t eq = item.find('=');
            if (eq == std::string::npos) {
                throw Error(loc, "expected key=value, got '" + item +
                                     "' (keys: " + key_list(entry->info) + ")");
            }
            const std::string key = item.substr(0, eq);
            std::size_t index = 0;
            while (index < entry->info.keys.size() && entry->info.keys[index].name != key) ++index;
            if (index == entry->info.keys.size()) {
                throw Error(loc, "unknown key '" + key + "' (keys: " + key_list(entry->info) + ")");
            }
            if (given[index]) throw Error(loc, "key '" + key + "' given twice");
            given[index] = true;
            out.values[index].second =
                parse_value(loc, entry->info.keys[index], item.substr(eq + 1));
            if (comma == std::string::npos) break;
            pos = comma + 1;
        }
    }
    return out;
}

std::vector<Triangle> builtin_triangles(const BuiltinSpec& spec, double time_s) {
    const Entry* entry = find_entry(spec.name);
    if (entry == nullptr) {
        throw InternalError("internal error: unknown builtin mesh '" + spec.name + "'");
    }
    return entry->make(spec, time_s);
}

std::string builtin_meshes_help() {
    std::string s;
    for (const BuiltinMeshInfo& info : builtin_meshes()) {
        std::string line = "  " + std::string(kPrefix) + info.name;
        for (std::size_t i = 0; i < info.keys.size(); ++i) {
            const BuiltinKey& k = info.keys[i];
            line += (i == 0 ? ":" : ",") + k.name + "=" + format_number(k.default_value, k.integer);
        }
        if (line.size() < 48) line.resize(48, ' ');
        s += line + " " + info.help + (info.animated ? " (animated)" : "") + "\n";
    }
    return s;
}

}  // namespace reel
