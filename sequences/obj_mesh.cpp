#include "sequences/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bvh/error.h"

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

[[noreturn]] void throw_bad_index(const std::string& path, std::size_t vertex_count) {
    std::string detail;
    const int line = first_bad_face_line(path, vertex_count, &detail);
    if (line > 0) throw Error(FileLoc{path, line}, detail);
    throw Error(FileLoc{path},
                "face vertex index out of range (" + std::to_string(vertex_count) + " vertices)");
}

}  // namespace

std::vector<Triangle> load_obj_triangles(const std::string& path,
                                         std::vector<std::string>* warnings) {
    const FileLoc loc{path};
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        throw Error(
            loc, ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file");
    }
    if (!std::filesystem::is_regular_file(status)) throw Error(loc, "not a regular file");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(),
                                     base_dir.c_str(), /*triangulate=*/true,
                                     /*default_vcols_fallback=*/false);
    if (!ok) {
        const std::string message = join_messages(split_messages(err));
        throw Error(loc, "cannot parse OBJ: " + (message.empty() ? "unknown error" : message));
    }

    const std::size_t vertex_count = attrib.vertices.size() / 3;
    const std::vector<std::string> messages = split_messages(warn + "\n" + err);
    for (const std::string& m : messages) {
        // Out-of-range indices are errors for reel, not the warnings tinyobjloader makes them.
        if (m.find("indices out of bounds") != std::string::npos &&
            m.find("Vertex indices") != std::string::npos) {
            throw_bad_index(path, vertex_count);
        }
        if (m.find("invalid vertex index") != std::string::npos) {
            throw_bad_index(path, vertex_count);
        }
    }
    if (warnings != nullptr) {
        for (const std::string& m : messages) warnings->push_back(path + ": " + m);
    }

    std::vector<Triangle> out;
    for (const tinyobj::shape_t& shape : shapes) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        if (indices.size() % 3 != 0) {
            throw InternalError("internal error: " + path + ": triangulated shape '" + shape.name +
                                "' has " + std::to_string(indices.size()) + " indices");
        }
        out.reserve(out.size() + indices.size() / 3);
        for (std::size_t i = 0; i < indices.size(); i += 3) {
            f32x4 v[3];
            for (int k = 0; k < 3; ++k) {
                const int index = indices[i + k].vertex_index;
                if (index < 0 || static_cast<std::size_t>(index) >= vertex_count) {
                    throw_bad_index(path, vertex_count);
                }
                const tinyobj::real_t* p = &attrib.vertices[3 * static_cast<std::size_t>(index)];
                v[k] = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                        static_cast<float>(p[2]), 0.0f};
            }
            out.push_back({v[0], v[1], v[2]});
        }
    }
    if (out.empty())
        throw Error(loc, "no triangles (" + std::to_string(vertex_count) + " vertices)");
    return out;
}

}  // namespace reel
