#include "sequences/encoded_image.h"

#include <stb_image.h>

#include <climits>
#include <cstdint>
#include <cstring>

namespace reel {
namespace {

std::uint32_t big_endian32(const unsigned char* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
           std::uint32_t{p[3]};
}

// A PNG is its 8-byte signature and then chunks: length (4 bytes, big endian), type (4), data
// (length bytes), CRC (4), up to IEND (PNG specification, section 5).
std::optional<std::string> png_chunk_problem(const unsigned char* data, std::size_t size) {
    std::size_t at = 8;
    while (at + 8 <= size) {
        const std::uint32_t length = big_endian32(data + at);
        const std::string type(reinterpret_cast<const char*>(data + at + 4), 4);
        const std::size_t left = size - at - 8;
        if (length > left || left - length < 4) {
            return "is a truncated PNG (its " + type + " chunk claims " + std::to_string(length) +
                   " bytes, " + std::to_string(left < 4 ? 0 : left - 4) + " are there)";
        }
        if (type == "IEND") return std::nullopt;
        at += 8 + std::size_t{length} + 4;
    }
    return "is a truncated PNG (it ends before its IEND chunk)";
}

}  // namespace

std::optional<std::string> encoded_image_problem(const unsigned char* data, std::size_t size) {
    if (size > static_cast<std::size_t>(INT_MAX)) return "is over 2 GiB";
    int width = 0, height = 0, components = 0;
    if (!stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &components)) {
        return std::string("cannot be decoded (") + stbi_failure_reason() + ")";
    }
    if (static_cast<long long>(width) * height > kMaxTexturePixels) {
        return "is " + std::to_string(width) + " x " + std::to_string(height) +
               " pixels; reel decodes textures of at most " + std::to_string(kMaxTexturePixels) +
               " pixels (8192 x 8192)";
    }
    static constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size >= 8 && std::memcmp(data, kPngSignature, 8) == 0) return png_chunk_problem(data, size);
    return std::nullopt;
}

}  // namespace reel
