#include "sequences/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <limits>
#include <sstream>
#include <string_view>

#include "kernels/host/error.h"

namespace reel {
namespace {

// tinyobjloader's messages are "\n"-separated (sometimes "\n\n" or "\n."); one entry per line.
std::vector<std::string> split_messages(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(" \t\r.");
        if (first == std::string::npos) continue;
        const std::size_t last = line.find_last_not_of(" \t\r");
        out.push_back(line.substr(first, last - first + 1));
    }
    return out;
}

std::string join_messages(const std::vector<std::string>& messages) {
    std::string s;
    for (const std::string& m : messages) s += (s.empty() ? "" : "; ") + m;
    return s;
}

// tinyobjloader only warns about out-of-range face indices (and drops some such faces), so
// reel re-reads the file on that path to name the first offending line. Returns 0 when none.
// Positive indices may refer forward (tinyobjloader accepts that); negative ones are relative.
int first_bad_face_line(const std::string& path, std::size_t total_vertices, std::string* detail) {
    std::ifstream in(path);
    std::string line;
    long long vertex_count = 0;  // defined so far
    for (int line_number = 1; std::getline(in, line); ++line_number) {
        std::istringstream tokens(line);
        std::string command;
        tokens >> command;
        if (command == "v") {
            ++vertex_count;
        } else if (command == "f") {
            std::string corner;
            while (tokens >> corner) {
                const long long index = std::strtoll(corner.c_str(), nullptr, 10);
                const bool bad = index < 0
                                     ? vertex_count + index < 0
                                     : index == 0 || index > static_cast<long long>(total_vertices);
                if (bad) {
                    *detail = "face vertex index " + std::to_string(index) + " out of range (" +
                              std::to_string(index < 0 ? vertex_count : total_vertices) +
                              (index < 0 ? " vertices defined so far)" : " vertices)");
                    return line_number;
                }
            }
        }
    }
    return 0;
}

// The whitespace-separated words of `line`, up to a '#' comment.
std::vector<std::string_view> words_of(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i == line.size() || line[i] == '#') break;
        const std::size_t begin = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        words.push_back(line.substr(begin, i - begin));
    }
    return words;
}

// A decimal floating-point number as OBJ writers write it: an optional sign, digits, a point,
// an exponent (std::from_chars: no locale, no hex, which tinyobjloader would read as 0).
// "nan" and "inf" parse there too, and are refused by name.
enum class Coordinate { finite, not_a_number, beyond_float };
Coordinate parse_coordinate(std::string_view word) {
    if (!word.empty() && word[0] == '+') word.remove_prefix(1);
    if (word.empty() || word.find_first_of("nNiI") != std::string_view::npos)
        return Coordinate::not_a_number;
    double value = 0;
    const auto [end, ec] =
        std::from_chars(word.data(), word.data() + word.size(), value, std::chars_format::general);
    if (end != word.data() + word.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range))
        return Coordinate::not_a_number;
    // Out of double range (1e400) leaves `value` unset: beyond float range as well.
    if (ec == std::errc::result_out_of_range ||
        std::fabs(value) > std::numeric_limits<float>::max())
        return Coordinate::beyond_float;
    return Coordinate::finite;
}

// tinyobjloader reads a coordinate it cannot parse ("zero", "nan", "NaN") as 0 or NaN without a
// word, and one beyond float range (1e39) as Inf; reel re-reads the vertex lines and names the
// first such line. strtod would accept "nan" and "inf", so those are refused by name.
// Throws Error(file:line) for the first `v` line with a coordinate that is not a finite float,
// or with fewer than three coordinates.
// Also throws for the first `f` line with fewer than three corners: tinyobjloader drops such a
// face with a "Degenerated face found" that names neither the file's line nor the face, and a
// mesh then renders with a hole (or fails with "no triangles") and nothing to go on.
void check_vertex_and_face_lines(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    for (int line_number = 1; std::getline(in, line); ++line_number) {
        const std::vector<std::string_view> words = words_of(line);
        if (!words.empty() && words[0] == "f" && words.size() < 4)
            throw Error(FileLoc{path, line_number}, "a face needs at least 3 vertices (got " +
                                                        std::to_string(words.size() - 1) + ")");
        if (words.empty() || words[0] != "v") continue;
        for (std::size_t k = 1; k < words.size(); ++k) {
            const std::string word(words[k]);
            const Coordinate c = parse_coordinate(words[k]);
            if (c == Coordinate::not_a_number)
                throw Error(FileLoc{path, line_number},
                            "vertex coordinate '" + word + "' is not a number");
            if (c == Coordinate::beyond_float)
                throw Error(FileLoc{path, line_number},
                            "vertex coordinate " + word + " is beyond the float range");
        }
        if (words.size() < 4)
            throw Error(
                FileLoc{path, line_number},
                "a vertex needs x y z (got " + std::to_string(words.size() - 1) + " coordinates)");
    }
}

[[noreturn]] void throw_bad_index(const std::string& path, std::size_t vertex_count) {
    std::string detail;
    const int line = first_bad_face_line(path, vertex_count, &detail);
    if (line > 0) throw Error(FileLoc{path, line}, detail);
    throw Error(FileLoc{path},
                "face vertex index out of range (" + std::to_string(vertex_count) + " vertices)");
}

struct ParsedObj {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::size_t vertex_count = 0;
};

// Reads and checks `path`: the file exists, parses, and every face index is in range.
ParsedObj parse_obj(const std::string& path, std::vector<std::string>* warnings) {
    const FileLoc loc{path};
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        throw Error(
            loc, ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file");
    }
    if (!std::filesystem::is_regular_file(status)) throw Error(loc, "not a regular file");

    ParsedObj obj;
    std::string warn, err;
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    const bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &warn, &err,
                                     path.c_str(), base_dir.c_str(), /*triangulate=*/true,
                                     /*default_vcols_fallback=*/false);
    if (!ok) {
        const std::string message = join_messages(split_messages(err));
        throw Error(loc, "cannot parse OBJ: " + (message.empty() ? "unknown error" : message));
    }

    check_vertex_and_face_lines(path);
    obj.vertex_count = obj.attrib.vertices.size() / 3;
    const std::vector<std::string> messages = split_messages(warn + "\n" + err);
    for (const std::string& m : messages) {
        // Out-of-range indices are errors for reel, not the warnings tinyobjloader makes them.
        if (m.find("indices out of bounds") != std::string::npos &&
            m.find("Vertex indices") != std::string::npos) {
            throw_bad_index(path, obj.vertex_count);
        }
        if (m.find("invalid vertex index") != std::string::npos) {
            throw_bad_index(path, obj.vertex_count);
        }
    }
    if (warnings != nullptr) {
        for (const std::string& m : messages) warnings->push_back(path + ": " + m);
    }
    for (const tinyobj::shape_t& shape : obj.shapes) {
        if (shape.mesh.indices.size() % 3 != 0) {
            throw InternalError("internal error: " + path + ": triangulated shape '" + shape.name +
                                "' has " + std::to_string(shape.mesh.indices.size()) + " indices");
        }
        for (const tinyobj::index_t& corner : shape.mesh.indices) {
            if (corner.vertex_index < 0 ||
                static_cast<std::size_t>(corner.vertex_index) >= obj.vertex_count)
                throw_bad_index(path, obj.vertex_count);
        }
    }
    return obj;
}

f32x4 vertex(const ParsedObj& obj, const tinyobj::index_t& corner) {
    const tinyobj::real_t* p =
        &obj.attrib.vertices[3 * static_cast<std::size_t>(corner.vertex_index)];
    return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), 0.0f};
}

std::size_t triangle_count(const ParsedObj& obj) {
    std::size_t n = 0;
    for (const tinyobj::shape_t& shape : obj.shapes) n += shape.mesh.indices.size() / 3;
    return n;
}

void require_triangles(const std::string& path, const ParsedObj& obj) {
    if (triangle_count(obj) == 0)
        throw Error(FileLoc{path},
                    "no triangles (" + std::to_string(obj.vertex_count) + " vertices)");
}

float mean3(const float v[3]) { return (v[0] + v[1] + v[2]) / 3.0f; }

MtlValues mtl_values(const tinyobj::material_t& m) {
    MtlValues v;
    v.name = m.name;
    for (int k = 0; k < 3; ++k) {
        v.kd[k] = static_cast<float>(m.diffuse[k]);
        v.ks[k] = static_cast<float>(m.specular[k]);
        v.ke[k] = static_cast<float>(m.emission[k]);
    }
    v.ns = static_cast<float>(m.shininess);
    v.ni = static_cast<float>(m.ior);
    v.d = static_cast<float>(m.dissolve);
    v.illum = m.illum;
    return v;
}

// The geometric normal of a triangle, or +z for a degenerate one (its shading never matters:
// a zero-area triangle is never hit).
glm::vec3 face_normal(const Triangle& t) {
    const glm::vec3 a(t.v0.x, t.v0.y, t.v0.z), b(t.v1.x, t.v1.y, t.v1.z), c(t.v2.x, t.v2.y, t.v2.z);
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    return length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

std::vector<Triangle> load_obj_triangles(const std::string& path,
                                         std::vector<std::string>* warnings) {
    const ParsedObj obj = parse_obj(path, warnings);
    require_triangles(path, obj);
    std::vector<Triangle> out;
    out.reserve(triangle_count(obj));
    for (const tinyobj::shape_t& shape : obj.shapes) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        for (std::size_t i = 0; i < indices.size(); i += 3)
            out.push_back({vertex(obj, indices[i]), vertex(obj, indices[i + 1]),
                           vertex(obj, indices[i + 2])});
    }
    return out;
}

Material material_from_mtl(const MtlValues& mtl) {
    Material m;
    m.name = mtl.name;
    m.base_color = {mtl.kd[0], mtl.kd[1], mtl.kd[2]};
    m.specular = std::max(0.0f, mean3(mtl.ks));
    // Ns 0 would light the whole hemisphere with the highlight (pow(x, 0) = 1).
    m.shininess = std::max(1.0f, mtl.ns);
    m.ior = mtl.ni > 0.0f ? mtl.ni : 1.0f;
    m.transmission = std::clamp(1.0f - mtl.d, 0.0f, 1.0f);
    m.emission = {std::max(0.0f, mtl.ke[0]), std::max(0.0f, mtl.ke[1]), std::max(0.0f, mtl.ke[2])};
    if (mtl.illum == 3 || mtl.illum == 5) {
        // The MTL spec scales ray-traced reflection by Ks; a black Ks would make the mirror
        // model a no-op, which is never what an exporter that wrote illum 3 meant.
        const float ks = mean3(mtl.ks);
        m.mirror = ks > 0.0f ? std::min(ks, 1.0f) : 1.0f;
    }
    if (mtl.illum == 7) m.transmission = 1.0f;
    return m;
}

FrameScene load_obj_scene(const std::string& path, std::vector<std::string>* warnings) {
    const ParsedObj obj = parse_obj(path, warnings);
    require_triangles(path, obj);
    FrameScene scene;
    for (const tinyobj::material_t& m : obj.materials)
        scene.materials.push_back(material_from_mtl(mtl_values(m)));
    const auto default_id = static_cast<std::uint32_t>(scene.materials.size());
    bool uses_default = false;

    bool any_normals = false;
    const std::size_t normal_count = obj.attrib.normals.size() / 3;
    for (const tinyobj::shape_t& shape : obj.shapes)
        for (const tinyobj::index_t& corner : shape.mesh.indices)
            any_normals |= corner.normal_index >= 0 &&
                           static_cast<std::size_t>(corner.normal_index) < normal_count;

    const std::size_t n = triangle_count(obj);
    scene.triangles.reserve(n);
    scene.material_ids.reserve(n);
    if (any_normals) scene.normals.reserve(3 * n);
    for (const tinyobj::shape_t& shape : obj.shapes) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        for (std::size_t i = 0; i < indices.size(); i += 3) {
            const Triangle t{vertex(obj, indices[i]), vertex(obj, indices[i + 1]),
                             vertex(obj, indices[i + 2])};
            scene.triangles.push_back(t);
            // tinyobjloader gives -1 for faces before any usemtl and for unknown names.
            const std::size_t face = i / 3;
            const int id =
                face < shape.mesh.material_ids.size() ? shape.mesh.material_ids[face] : -1;
            const bool known = id >= 0 && static_cast<std::size_t>(id) < obj.materials.size();
            uses_default |= !known;
            scene.material_ids.push_back(known ? static_cast<std::uint32_t>(id) : default_id);
            if (!any_normals) continue;
            for (int k = 0; k < 3; ++k) {
                const int ni = indices[i + k].normal_index;
                glm::vec3 normal(0.0f);
                if (ni >= 0 && static_cast<std::size_t>(ni) < normal_count) {
                    const tinyobj::real_t* p =
                        &obj.attrib.normals[3 * static_cast<std::size_t>(ni)];
                    normal = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                              static_cast<float>(p[2])};
                }
                const float length = glm::length(normal);
                scene.normals.push_back(length > 0.0f && std::isfinite(length) ? normal / length
                                                                               : face_normal(t));
            }
        }
    }
    if (uses_default || scene.materials.empty()) {
        Material grey;
        grey.name = "default";
        grey.base_color = glm::vec3(0.7f);
        scene.materials.push_back(grey);
    }
    return scene;
}

}  // namespace reel
