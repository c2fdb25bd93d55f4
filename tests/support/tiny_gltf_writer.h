#pragma once
// Builds small glTF files for the loader tests: a binary buffer written beside a JSON file.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "tests/support/scratch_dir.h"

namespace reel::test {

// The bytes of one .bin buffer. Each add_* returns the byte offset of what it appended and
// pads to 4 bytes afterwards.
class BinaryBuffer {
  public:
    template <typename T>
    std::size_t add(const std::vector<T>& values) {
        const std::size_t offset = bytes_.size();
        bytes_.resize(offset + values.size() * sizeof(T));
        if (!values.empty())
            std::memcpy(bytes_.data() + offset, values.data(), values.size() * sizeof(T));
        while (bytes_.size() % 4 != 0) bytes_.push_back('\0');
        return offset;
    }
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
};

// One bufferView over buffer 0, the only buffer write_gltf writes. Stride 0 leaves "byteStride"
// out (tightly packed).
struct BufferView {
    std::size_t offset = 0;
    std::size_t length = 0;
    std::size_t stride = 0;
};

// The "bufferViews" member of a json_body, one view per entry in order (accessors name them by
// position), so tests spell out only the offsets and lengths that differ.
inline std::string buffer_views(const std::vector<BufferView>& views) {
    std::string json = "\"bufferViews\": [";
    for (std::size_t i = 0; i < views.size(); ++i) {
        json += std::string(i == 0 ? "\n  " : ",\n  ") +
                "{\"buffer\": 0, \"byteOffset\": " + std::to_string(views[i].offset) +
                ", \"byteLength\": " + std::to_string(views[i].length);
        if (views[i].stride != 0) json += ", \"byteStride\": " + std::to_string(views[i].stride);
        json += "}";
    }
    return json + "]";
}

// Writes name.bin and name.gltf into dir; `json_body` is everything inside the top-level
// object except "asset" and "buffers". Returns the .gltf path.
inline std::string write_gltf(const ScratchDir& dir, const std::string& name,
                              const BinaryBuffer& buffer, const std::string& json_body) {
    dir.write(name + ".bin", buffer.bytes());
    return dir.write(name + ".gltf",
                     "{\"asset\": {\"version\": \"2.0\"},\n\"buffers\": [{\"uri\": \"" + name +
                         ".bin\", \"byteLength\": " + std::to_string(buffer.bytes().size()) +
                         "}],\n" + json_body + "}\n");
}

// One triangle with NORMAL and TEXCOORD_0 drawn by a mirroring node (scale -2, 1, 1), and the
// same positions without attributes or material drawn by a second node at z = 5; with
// `plain_instance`, a third node draws the first mesh again, unmirrored, at x = 3. The host
// path's expected values are in gltf_geometry_test.cpp; device_rig_test.cpp poses the file on
// the device against the host path.
inline std::string write_mirroring_gltf(const ScratchDir& dir, bool plain_instance = false) {
    BinaryBuffer bin;
    const std::size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const float s = 0.70710678f;
    const std::size_t nrm = bin.add(std::vector<float>{s, s, 0, s, s, 0, 0, 0, 1});
    const std::size_t uv = bin.add(std::vector<float>{0, 0, 1, 0, 0, 1});
    const std::string third = plain_instance ? R"(, {"mesh": 0, "translation": [3, 0, 0]})" : "";
    return write_gltf(dir, "mirroring", bin,
                      buffer_views({{pos, 36}, {nrm, 36}, {uv, 24}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}],
"materials": [{"name": "only"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                            "material": 0}]},
           {"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"mesh": 0, "scale": [-2, 1, 1]}, {"mesh": 1, "translation": [0, 0, 5]})" +
                          third + R"(],
"scenes": [{"nodes": [0, 1)" +
                          (plain_instance ? std::string(", 2") : std::string()) + R"(]}]
)");
}

// Two scenes that show different meshes: scene 0 "Day" a triangle at z = 0, scene 1 "Night" a
// quad (two triangles) at z = 5. `default_scene` is the file's "scene"; `names` false leaves
// the scenes unnamed. Written as `name`.gltf and `name`.bin, so one ScratchDir (its path is
// per test, not per instance) can hold several.
inline std::string write_two_scene_gltf(const ScratchDir& dir, const std::string& name,
                                        int default_scene, bool names = true) {
    BinaryBuffer bin;
    const std::size_t tri = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t quad = bin.add(std::vector<float>{0, 0, 5, 1, 0, 5, 1, 1, 5, 0, 1, 5});
    const std::size_t indices = bin.add(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    const std::string day = names ? R"("name": "Day", )" : "";
    const std::string night = names ? R"("name": "Night", )" : "";
    return write_gltf(dir, name, bin,
                      buffer_views({{tri, 36}, {quad, 48}, {indices, 12}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]},
           {"primitives": [{"attributes": {"POSITION": 1}, "indices": 2}]}],
"nodes": [{"mesh": 0}, {"mesh": 1}],
"scenes": [{)" + day + R"("nodes": [0]}, {)" +
                          night + R"("nodes": [1]}],
"scene": )" + std::to_string(default_scene) +
                          "\n");
}

// A textured triangle drawn twice, by materials 0 and 1, whose baseColorTextures (textures 0
// and 1) both show image 0, given as `image_json`. The buffer also holds `image_bytes` (for
// an image in a bufferView: bufferView 2).
inline std::string write_textured_gltf(const ScratchDir& dir, const std::string& name,
                                       const std::string& image_json,
                                       const std::string& image_bytes = {}) {
    BinaryBuffer bin;
    const std::size_t pos = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t uv = bin.add(std::vector<float>{0, 0, 1, 0, 0, 1});
    std::vector<BufferView> views = {{pos, 36}, {uv, 24}};
    // glTF wants byteLength >= 1, so the image's view only when there are bytes.
    if (!image_bytes.empty())
        views.push_back({bin.add(std::vector<char>(image_bytes.begin(), image_bytes.end())),
                         image_bytes.size()});
    return write_gltf(dir, name, bin, buffer_views(views) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
"images": [)" + image_json + R"(],
"textures": [{"source": 0}, {"source": 0}],
"materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
              {"pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0},
                           {"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 1}]}],
"nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]
)");
}

// A data URI of the PNG signature and then 23 bytes that are no chunk: 31 bytes (issue 26).
inline constexpr const char* kCorruptPngUri =
    "data:image/png;base64,iVBORw0KGgp0aGlzIGlzIG5vdCBhIFBORyBjaHVuaw==";

}  // namespace reel::test
