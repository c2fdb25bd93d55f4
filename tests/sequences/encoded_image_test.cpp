// encoded_image_problem(): the checks a texture's bytes pass before stb_image decodes them.

#include "sequences/encoded_image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace reel {
namespace {

std::vector<unsigned char> read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A real PNG from the shared test data (AnimatedCube's base colour texture).
std::vector<unsigned char> sample_png() {
    const auto png = read_file(std::filesystem::path(REEL_SHARED_DATA_DIR) /
                               "gltf/AnimatedCube/AnimatedCube_BaseColor.png");
    EXPECT_GT(png.size(), 64u);
    return png;
}

void put_big_endian32(std::vector<unsigned char>& bytes, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<unsigned char>(v >> (24 - 8 * i));
}

std::string problem_of(const std::vector<unsigned char>& bytes) {
    const auto p = encoded_image_problem(bytes.data(), bytes.size());
    return p ? *p : "";
}

TEST(EncodedImage, AWholePngPasses) { EXPECT_EQ(problem_of(sample_png()), ""); }

TEST(EncodedImage, AChunkLongerThanTheFileIsATruncatedPng) {
    auto png = sample_png();
    // The first chunk after IHDR (8-byte signature, IHDR: 4 + 4 + 13 + 4 bytes).
    put_big_endian32(png, 8 + 25, 1u << 30);
    const std::string p = problem_of(png);
    EXPECT_NE(p.find("truncated PNG"), std::string::npos) << p;
    EXPECT_NE(p.find("claims 1073741824 bytes"), std::string::npos) << p;
}

TEST(EncodedImage, APngCutShortIsATruncatedPng) {
    auto png = sample_png();
    png.resize(png.size() - 12);  // IEND (12 bytes) gone
    EXPECT_NE(problem_of(png).find("truncated PNG"), std::string::npos) << problem_of(png);
}

TEST(EncodedImage, DimensionsPastTheTextureLimitAreRefused) {
    auto png = sample_png();
    put_big_endian32(png, 16, 8193);  // IHDR width
    put_big_endian32(png, 20, 8192);  // IHDR height
    const std::string p = problem_of(png);
    EXPECT_NE(p.find("8193 x 8192 pixels"), std::string::npos) << p;
    put_big_endian32(png, 16, 8192);
    EXPECT_EQ(problem_of(png), "");  // exactly the limit: fine (stb reads only the header)
}

TEST(EncodedImage, BytesThatAreNoImageCannotBeDecoded) {
    const std::vector<unsigned char> junk(100, 0x42);
    EXPECT_NE(problem_of(junk).find("cannot be decoded"), std::string::npos) << problem_of(junk);
}

}  // namespace
}  // namespace reel
