#pragma once
// Checks on a texture's encoded bytes before stb_image (through tinygltf) decodes them. stb
// trusts sizes that the file declares and allocates them before it reads the data: a PNG chunk
// that claims a gigabyte makes it reserve 2 GiB for a file of a few kilobytes (found by
// reel_gltf_fuzzer), and declared dimensions are allocated whole. Files that fail these checks
// could not decode anyway (truncated), or would not fit a texture reel can hold.

#include <cstddef>
#include <optional>
#include <string>

namespace reel {

// Textures hold float RGBA: 16 bytes a pixel, 1 GiB at this many pixels (8192 x 8192).
inline constexpr long long kMaxTexturePixels = 8192LL * 8192LL;

// Why the encoded image `data` must not be decoded, or nothing. Checks the dimensions the
// header declares (any format stb_image reads) and, for a PNG, that every chunk fits in the
// bytes there are.
std::optional<std::string> encoded_image_problem(const unsigned char* data, std::size_t size);

}  // namespace reel
