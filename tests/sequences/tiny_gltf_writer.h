#pragma once
// Builds small glTF files for the loader tests: a binary buffer written beside a JSON file.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "tests/sequences/test_files.h"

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

}  // namespace reel::test
