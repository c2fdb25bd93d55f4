#include "sequences/gltf_accessor.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#include "kernels/host/error.h"

namespace reel {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

// The most values (elements times components) an accessor without a bufferView may stand for:
// 1 GiB of floats. Its elements are zeros that the file does not hold (glTF 2.0 section
// 3.6.2.3), so nothing else bounds its count: a count of 2^31 in a few bytes of JSON would
// make reel fill 24 GiB for a VEC3, and a larger one overflows the sparse ranges' sizes.
constexpr std::size_t kMaxZeroFilledValues = std::size_t{1} << 28;

[[noreturn]] void fail(const std::string& file, int accessor, const std::string& what) {
    throw Error(FileLoc{file}, "accessor " + std::to_string(accessor) + ": " + what);
}

int component_size(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

// Rows of a matrix type, 0 for scalars and vectors.
int matrix_rows(int type) {
    switch (type) {
        case TINYGLTF_TYPE_MAT2:
            return 2;
        case TINYGLTF_TYPE_MAT3:
            return 3;
        case TINYGLTF_TYPE_MAT4:
            return 4;
        default:
            return 0;
    }
}

int component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return matrix_rows(type) * matrix_rows(type);
    }
}

// Where each component of one element lies. Matrix columns start on 4-byte boundaries
// (glTF 2.0 section 3.6.2.4), which only matters for 1- and 2-byte components.
struct ElementLayout {
    int component_type = 0;
    int components = 0;
    int size = 0;    // bytes of one element, padding included
    int column = 0;  // bytes between matrix columns (0 for non-matrices)
    int rows = 0;    // matrix rows (0 for non-matrices)
    bool normalized = false;

    std::size_t offset(int c) const {
        const int csize = component_size(component_type);
        if (rows == 0) return static_cast<std::size_t>(c) * csize;
        return static_cast<std::size_t>(c / rows) * column +
               static_cast<std::size_t>(c % rows) * csize;
    }
};

// The bytes [offset, offset + length) of a buffer view, checked against its buffer.
const unsigned char* view_bytes(const tinygltf::Model& model, int view_index, std::size_t offset,
                                std::size_t length, const std::string& file, int accessor,
                                const char* what) {
    if (view_index < 0 || view_index >= static_cast<int>(model.bufferViews.size())) {
        fail(file, accessor,
             std::string(what) + " bufferView " + std::to_string(view_index) + " does not exist");
    }
    const tinygltf::BufferView& view = model.bufferViews[view_index];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
        fail(file, accessor,
             "bufferView " + std::to_string(view_index) + " names buffer " +
                 std::to_string(view.buffer) + ", which does not exist");
    }
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        fail(file, accessor,
             "bufferView " + std::to_string(view_index) + " lies outside its buffer (" +
                 std::to_string(data.size()) + " bytes)");
    }
    if (offset > view.byteLength || length > view.byteLength - offset) {
        fail(file, accessor,
             std::string(what) + " needs bytes " + std::to_string(offset) + ".." +
                 std::to_string(offset + length) + " of bufferView " + std::to_string(view_index) +
                 ", which has " + std::to_string(view.byteLength));
    }
    return data.data() + view.byteOffset + offset;
}

template <typename T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

float decode_float(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float v = load<std::int8_t>(p);
            return normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const float v = load<std::uint8_t>(p);
            return normalized ? v / 255.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const float v = load<std::int16_t>(p);
            return normalized ? std::max(v / 32767.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const float v = load<std::uint16_t>(p);
            return normalized ? v / 65535.0f : v;
        }
        default:
            return static_cast<float>(load<std::uint32_t>(p));
    }
}

std::uint32_t decode_uint(const unsigned char* p, int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return load<std::uint8_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<std::uint16_t>(p);
        default:
            return load<std::uint32_t>(p);
    }
}

const tinygltf::Accessor& get_accessor(const tinygltf::Model& model, int index,
                                       const std::string& file) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
        fail(file, index,
             "does not exist (" + std::to_string(model.accessors.size()) + " accessors)");
    }
    return model.accessors[index];
}

ElementLayout element_layout(const tinygltf::Accessor& a, const std::string& file, int index) {
    ElementLayout e;
    e.component_type = a.componentType;
    e.components = component_count(a.type);
    e.rows = matrix_rows(a.type);
    e.normalized = a.normalized;
    const int csize = component_size(a.componentType);
    if (csize == 0)
        fail(file, index, "unsupported componentType " + std::to_string(a.componentType));
    if (e.components == 0) fail(file, index, "unsupported type " + std::to_string(a.type));
    if (e.rows > 0) {
        e.column = (e.rows * csize + 3) / 4 * 4;
        e.size = e.column * e.rows;
    } else {
        e.size = e.components * csize;
    }
    return e;
}

// Reads every component of every element through decode(bytes) -> T: the dense part (or
// zeros), then the sparse substitutions. Output is count * components values.
template <typename T, typename Decode>
std::vector<T> read_flat(const tinygltf::Model& model, int index, const std::string& file,
                         const ElementLayout& e, Decode decode) {
    const tinygltf::Accessor& a = model.accessors[index];
    const std::size_t count = a.count;
    // Check the dense range before allocating, so a bogus count fails cleanly.
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    if (a.bufferView >= 0 && count > 0) {
        if (a.bufferView >= static_cast<int>(model.bufferViews.size())) {
            fail(file, index, "bufferView " + std::to_string(a.bufferView) + " does not exist");
        }
        const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
        stride = view.byteStride != 0 ? view.byteStride : e.size;
        if (stride < static_cast<std::size_t>(e.size)) {
            fail(file, index,
                 "byteStride " + std::to_string(stride) + " is smaller than one element (" +
                     std::to_string(e.size) + " bytes)");
        }
        if (count - 1 > (SIZE_MAX - e.size) / stride) fail(file, index, "count is too large");
        const std::size_t length = stride * (count - 1) + e.size;
        base = view_bytes(model, a.bufferView, a.byteOffset, length, file, index, "data");
    }
    if (base == nullptr && count > kMaxZeroFilledValues / e.components) {
        fail(file, index,
             "count " + std::to_string(count) +
                 " is too large for an accessor without a bufferView (at most " +
                 std::to_string(kMaxZeroFilledValues / e.components) + " elements of this type)");
    }
    std::vector<T> out(count * e.components, T{});
    if (base != nullptr) {
        for (std::size_t i = 0; i < count; ++i) {
            for (int c = 0; c < e.components; ++c) {
                out[i * e.components + c] = decode(base + i * stride + e.offset(c));
            }
        }
    }
    if (a.sparse.isSparse && a.sparse.count > 0) {
        const std::size_t n = static_cast<std::size_t>(a.sparse.count);
        if (n > count) {
            fail(file, index,
                 "sparse count " + std::to_string(n) + " exceeds count " + std::to_string(count));
        }
        const int index_type = a.sparse.indices.componentType;
        const int index_size = component_size(index_type);
        if (index_size == 0 || index_type == TINYGLTF_COMPONENT_TYPE_BYTE ||
            index_type == TINYGLTF_COMPONENT_TYPE_SHORT ||
            index_type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            fail(file, index,
                 "sparse indices have componentType " + std::to_string(index_type) +
                     " (expected an unsigned integer type)");
        }
        const unsigned char* indices =
            view_bytes(model, a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
                       n * index_size, file, index, "sparse indices");
        const unsigned char* values =
            view_bytes(model, a.sparse.values.bufferView, a.sparse.values.byteOffset, n * e.size,
                       file, index, "sparse values");
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t target = decode_uint(indices + k * index_size, index_type);
            if (target >= count) {
                fail(file, index,
                     "sparse index " + std::to_string(target) + " out of range (count " +
                         std::to_string(count) + ")");
            }
            for (int c = 0; c < e.components; ++c) {
                out[static_cast<std::size_t>(target) * e.components + c] =
                    decode(values + k * e.size + e.offset(c));
            }
        }
    }
    return out;
}

}  // namespace

AccessorFloats read_accessor_floats(const tinygltf::Model& model, int index,
                                    const std::string& file) {
    const tinygltf::Accessor& a = get_accessor(model, index, file);
    const ElementLayout e = element_layout(a, file, index);
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && a.normalized) {
        fail(file, index, "normalized UNSIGNED_INT is not allowed");
    }
    AccessorFloats out;
    out.components = e.components;
    out.values = read_flat<float>(model, index, file, e, [&e](const unsigned char* p) {
        return decode_float(p, e.component_type, e.normalized);
    });
    return out;
}

std::vector<glm::vec3> read_accessor_vec3(const tinygltf::Model& model, int index,
                                          const std::string& file) {
    const tinygltf::Accessor& a = get_accessor(model, index, file);
    if (a.type != TINYGLTF_TYPE_VEC3) fail(file, index, "expected a VEC3 accessor");
    const AccessorFloats flat = read_accessor_floats(model, index, file);
    std::vector<glm::vec3> out(flat.count());
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = {flat.values[3 * i], flat.values[3 * i + 1], flat.values[3 * i + 2]};
    }
    return out;
}

std::vector<std::uint32_t> read_accessor_uints(const tinygltf::Model& model, int index,
                                               const std::string& file) {
    const tinygltf::Accessor& a = get_accessor(model, index, file);
    const ElementLayout e = element_layout(a, file, index);
    const bool unsigned_type = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                               a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                               a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (!unsigned_type || a.normalized) {
        fail(file, index,
             "expected unsigned integers, got componentType " + std::to_string(a.componentType) +
                 (a.normalized ? " (normalized)" : ""));
    }
    return read_flat<std::uint32_t>(model, index, file, e, [&e](const unsigned char* p) {
        return decode_uint(p, e.component_type);
    });
}

}  // namespace reel
