#include "sequences/gltf_accessor.h"

#include <gtest/gtest.h>

#include "sequences/gltf_mesh.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

// One file with several accessors over one buffer; see the JSON for what each holds.
class GltfAccessor : public ::testing::Test {
  protected:
    void SetUp() override {
        test::BinaryBuffer bin;
        const std::size_t dense = bin.add(std::vector<float>{0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3});
        const std::size_t sparse_idx = bin.add(std::vector<std::uint32_t>{3, 1});
        const std::size_t sparse_val = bin.add(std::vector<float>{30, 31, 32, 10, 11, 12});
        const std::size_t u8_idx = bin.add(std::vector<std::uint8_t>{0, 2});
        const std::size_t u8_norm = bin.add(std::vector<std::uint8_t>{0, 255, 51});
        const std::size_t i16_norm = bin.add(std::vector<std::int16_t>{-32768, 32767, 0});
        const std::size_t joints = bin.add(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6, 7, 8});
        // MAT2 of bytes: each 2-byte column padded to 4 bytes.
        const std::size_t mat2 = bin.add(std::vector<std::uint8_t>{1, 2, 0, 0, 3, 4, 0, 0});
        path_ = test::write_gltf(dir_, "accessors", bin,
                                 test::buffer_views({{dense, 48},
                                                     {sparse_idx, 8},
                                                     {sparse_val, 24},
                                                     {u8_idx, 2},
                                                     {u8_norm, 3},
                                                     {i16_norm, 6},
                                                     {joints, 16},
                                                     {mat2, 8}}) +
                                     R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
   "sparse": {"count": 2, "indices": {"bufferView": 1, "componentType": 5125},
              "values": {"bufferView": 2}}},
  {"componentType": 5126, "count": 3, "type": "VEC3",
   "sparse": {"count": 2, "indices": {"bufferView": 3, "componentType": 5121},
              "values": {"bufferView": 2}}},
  {"bufferView": 4, "componentType": 5121, "normalized": true, "count": 1, "type": "VEC3"},
  {"bufferView": 5, "componentType": 5122, "normalized": true, "count": 1, "type": "VEC3"},
  {"bufferView": 6, "componentType": 5123, "count": 2, "type": "VEC4"},
  {"bufferView": 7, "componentType": 5121, "count": 1, "type": "MAT2"},
  {"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3",
   "sparse": {"count": 2, "indices": {"bufferView": 6, "componentType": 5123},
              "values": {"bufferView": 2}}}
])");
        doc_ = std::make_unique<GltfDocument>(GltfDocument::load(path_));
    }

    // The message `read` fails with on this fixture's document.
    std::string error_of(void (*read)(const GltfDocument&, const std::string&)) const {
        return test::error_text([&] { read(*doc_, path_); });
    }

    test::ScratchDir dir_;
    std::string path_;
    std::unique_ptr<GltfDocument> doc_;
};

TEST_F(GltfAccessor, SparseValuesReplaceDenseOnes) {
    const std::vector<glm::vec3> v = read_accessor_vec3(doc_->model(), 0, path_);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(v[1], glm::vec3(10, 11, 12));
    EXPECT_EQ(v[2], glm::vec3(2, 2, 2));
    EXPECT_EQ(v[3], glm::vec3(30, 31, 32));
}

TEST_F(GltfAccessor, SparseWithoutBufferViewStartsFromZeros) {
    const std::vector<glm::vec3> v = read_accessor_vec3(doc_->model(), 1, path_);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0], glm::vec3(30, 31, 32));
    EXPECT_EQ(v[1], glm::vec3(0, 0, 0));
    EXPECT_EQ(v[2], glm::vec3(10, 11, 12));
}

TEST_F(GltfAccessor, NormalizedIntegersFollowTheSpec) {
    EXPECT_EQ(read_accessor_vec3(doc_->model(), 2, path_)[0], glm::vec3(0.0f, 1.0f, 0.2f));
    EXPECT_EQ(read_accessor_vec3(doc_->model(), 3, path_)[0], glm::vec3(-1.0f, 1.0f, 0.0f));
}

TEST_F(GltfAccessor, UnsignedVectorsAndPaddedMatrices) {
    EXPECT_EQ(read_accessor_uints(doc_->model(), 4, path_),
              (std::vector<std::uint32_t>{1, 2, 3, 4, 5, 6, 7, 8}));
    const AccessorFloats m = read_accessor_floats(doc_->model(), 5, path_);
    EXPECT_EQ(m.components, 4);
    EXPECT_EQ(m.values, (std::vector<float>{1, 2, 3, 4}));
}

TEST_F(GltfAccessor, ErrorsNameFileAndAccessor) {
    EXPECT_EQ(error_of([](const GltfDocument& d, const std::string& p) {
                  read_accessor_uints(d.model(), 0, p);
              }),
              path_ + ": accessor 0: expected unsigned integers, got componentType 5126");
    EXPECT_EQ(error_of([](const GltfDocument& d, const std::string& p) {
                  read_accessor_vec3(d.model(), 4, p);
              }),
              path_ + ": accessor 4: expected a VEC3 accessor");
    EXPECT_EQ(error_of([](const GltfDocument& d, const std::string& p) {
                  read_accessor_vec3(d.model(), 42, p);
              }),
              path_ + ": accessor 42: does not exist (7 accessors)");
    // Accessor 6 (count 2) takes its sparse indices 1, 2 from the joints view.
    EXPECT_EQ(error_of([](const GltfDocument& d, const std::string& p) {
                  read_accessor_vec3(d.model(), 6, p);
              }),
              path_ + ": accessor 6: sparse index 2 out of range (count 2)");
}

}  // namespace
}  // namespace reel
