#include "sequences/gltf_mesh.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>

#include "kernels/host/error.h"
#include "sequences/gltf_geometry.h"

namespace reel {
namespace {

// tinygltf's file reader with one check first: the file must be a regular file. tinygltf 2.7
// sizes its buffer by seeking to the end, and a buffer or image URI that resolves to a folder
// (found by reel_gltf_fuzzer: a URI of "%%%%..." decodes to the glTF's own folder) seeks to
// LLONG_MAX there, so it asked for an 8 EiB vector (std::bad_alloc) instead of reporting the
// URI. tinygltf puts "File read error : <path> : " before the message.
bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                       void* user_data) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (err) *err += "not a regular file";
        return false;
    }
    return tinygltf::ReadWholeFile(out, err, path, user_data);
}

// Images stay encoded (tinygltf's `as_is`): decoding every image of a file costs more than
// parsing it, and only base colour textures are ever decoded (gltf_materials.h).
// `user_data` is the model being loaded. tinygltf 2.7 hands an image's bufferView to this
// callback without checking it against its buffer (a bufferView past the end of a .glb's BIN
// chunk gave `bytes` beyond the buffer: found by reel_gltf_fuzzer), so it is checked here;
// tinygltf has parsed the buffers and bufferViews by then and checked both indices.
bool keep_encoded_image(tinygltf::Image* image, const int index, std::string* err, std::string*,
                        int, int, const unsigned char* bytes, int size, void* user_data) {
    if (image->bufferView >= 0) {
        const auto& model = *static_cast<const tinygltf::Model*>(user_data);
        const auto view_index = static_cast<std::size_t>(image->bufferView);
        const tinygltf::BufferView* view =
            view_index < model.bufferViews.size() ? &model.bufferViews[view_index] : nullptr;
        const std::vector<unsigned char>* data =
            view != nullptr && view->buffer >= 0 &&
                    static_cast<std::size_t>(view->buffer) < model.buffers.size()
                ? &model.buffers[static_cast<std::size_t>(view->buffer)].data
                : nullptr;
        if (data == nullptr || view->byteOffset > data->size() ||
            view->byteLength > data->size() - view->byteOffset || size < 0 ||
            static_cast<std::size_t>(size) != view->byteLength) {
            if (err != nullptr) {
                *err += "image " + std::to_string(index) + ": bufferView " +
                        std::to_string(image->bufferView) + " lies outside its buffer";
                if (data != nullptr) *err += " (" + std::to_string(data->size()) + " bytes)";
                *err += "\n";
            }
            return false;
        }
    }
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf's messages line by line, trimmed. A NUL (a %00 in a URI decodes to one) is written
// as \0: the messages end up in exception texts, which are printed as C strings.
std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        for (std::size_t nul = line.find('\0'); nul != std::string::npos; nul = line.find('\0'))
            line.replace(nul, 1, "\\0");
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos) continue;
        out.push_back(line.substr(first, line.find_last_not_of(" \t\r") - first + 1));
    }
    return out;
}

std::string one_line(const std::string& text) {
    std::string s;
    for (const std::string& line : split_lines(text)) s += (s.empty() ? "" : "; ") + line;
    return s.empty() ? "unknown error" : s;
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw Error(FileLoc{file}, what);
}

glm::dmat4 node_local_transform(const tinygltf::Node& node, int index, const std::string& file) {
    const std::string where = "node " + std::to_string(index) + ": ";
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) fail(file, where + "matrix must have 16 numbers");
        return glm::make_mat4(node.matrix.data());  // both column-major
    }
    glm::dvec3 t(0.0), s(1.0);
    glm::dquat r(1.0, 0.0, 0.0, 0.0);  // (w, x, y, z)
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) fail(file, where + "translation must have 3 numbers");
        t = glm::make_vec3(node.translation.data());
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) fail(file, where + "rotation must have 4 numbers");
        const std::vector<double>& q = node.rotation;  // glTF order: x, y, z, w
        r = glm::dquat(q[3], q[0], q[1], q[2]);
        if (glm::length(r) > 0.0) r = glm::normalize(r);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) fail(file, where + "scale must have 3 numbers");
        s = glm::make_vec3(node.scale.data());
    }
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
}

}  // namespace

GltfDocument::GltfDocument(std::string path, std::unique_ptr<tinygltf::Model> model)
    : path_(std::move(path)), model_(std::move(model)) {}
GltfDocument::GltfDocument(GltfDocument&&) noexcept = default;
GltfDocument& GltfDocument::operator=(GltfDocument&&) noexcept = default;
GltfDocument::~GltfDocument() = default;

GltfDocument GltfDocument::load(const std::string& path, std::vector<std::string>* warnings) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        fail(path,
             ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file");
    }
    if (!std::filesystem::is_regular_file(status)) fail(path, "not a regular file");
    const std::string ext = lower_extension(path);
    if (ext != ".glb" && ext != ".gltf") fail(path, "expected a .gltf or .glb file");

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_regular_file,
                           &tinygltf::WriteWholeFile, nullptr});
    auto model = std::make_unique<tinygltf::Model>();
    loader.SetImageLoader(keep_encoded_image, model.get());
    std::string err, warn;
    const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(model.get(), &err, &warn, path)
                                  : loader.LoadASCIIFromFile(model.get(), &err, &warn, path);
    if (!ok) fail(path, "cannot load glTF: " + one_line(err));
    if (warnings != nullptr) {
        for (const std::string& w : split_lines(warn)) warnings->push_back(path + ": " + w);
    }
    if (model->defaultScene >= static_cast<int>(model->scenes.size())) {
        fail(path, "default scene " + std::to_string(model->defaultScene) + " does not exist (" +
                       std::to_string(model->scenes.size()) + " scenes)");
    }
    return GltfDocument(path, std::move(model));
}

int GltfDocument::scene_index() const {
    if (model_->defaultScene >= 0) return model_->defaultScene;
    return model_->scenes.empty() ? -1 : 0;
}

int find_gltf_scene(const GltfDocument& doc, const std::string& selector) {
    const std::vector<tinygltf::Scene>& all = doc.model().scenes;
    // An empty selector must not match an unnamed scene.
    for (std::size_t i = 0; i < all.size() && !selector.empty(); ++i) {
        if (all[i].name == selector) return static_cast<int>(i);
    }
    if (!selector.empty() && std::all_of(selector.begin(), selector.end(),
                                         [](char c) { return c >= '0' && c <= '9'; })) {
        if (selector.size() < 10 && std::stoul(selector) < all.size()) return std::stoi(selector);
    }
    if (all.empty()) fail(doc.path(), "no scene '" + selector + "': the file has none");
    std::string names;
    for (std::size_t i = 0; i < all.size(); ++i) {
        names += (i == 0 ? "" : ", ") + std::to_string(i) +
                 (all[i].name.empty() ? " (unnamed)" : " '" + all[i].name + "'");
    }
    fail(doc.path(), "no scene '" + selector + "' (scenes: " + names + ")");
}

std::vector<std::string> gltf_scene_names(const GltfDocument& doc) {
    std::vector<std::string> names;
    for (const tinygltf::Scene& s : doc.model().scenes) names.push_back(s.name);
    return names;
}

GltfPose gltf_rest_pose(const GltfDocument& doc) {
    const tinygltf::Model& model = doc.model();
    GltfPose pose;
    pose.local_transforms.reserve(model.nodes.size());
    pose.morph_weights.reserve(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        pose.local_transforms.push_back(
            node_local_transform(model.nodes[i], static_cast<int>(i), doc.path()));
        pose.morph_weights.push_back(model.nodes[i].weights);
    }
    return pose;
}

std::vector<Triangle> gltf_triangles(const GltfDocument& doc, const GltfPose& pose) {
    const tinygltf::Model& model = doc.model();
    if (pose.local_transforms.size() != model.nodes.size() ||
        pose.morph_weights.size() != model.nodes.size()) {
        throw InternalError("internal error: " + doc.path() + ": pose has " +
                            std::to_string(pose.local_transforms.size()) + " nodes, file has " +
                            std::to_string(model.nodes.size()));
    }
    return GltfGeometry::prepare(doc).triangles(pose);
}

std::vector<std::uint32_t> triangle_list_indices(int mode,
                                                 const std::vector<std::uint32_t>& order) {
    const std::size_t n = order.size();
    switch (mode) {
        case TINYGLTF_MODE_TRIANGLES:
            if (n % 3 != 0) {
                throw Error(std::to_string(n) + " vertices do not make whole triangles");
            }
            return order;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
        case TINYGLTF_MODE_TRIANGLE_FAN: {
            std::vector<std::uint32_t> list;
            if (n < 3) return list;
            list.reserve(3 * (n - 2));
            for (std::size_t i = 0; i + 2 < n; ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                    const std::size_t odd = i % 2;
                    list.insert(list.end(), {order[i], order[i + 1 + odd], order[i + 2 - odd]});
                } else {
                    list.insert(list.end(), {order[i + 1], order[i + 2], order[0]});
                }
            }
            return list;
        }
        default:
            return {};
    }
}

std::vector<Triangle> load_gltf_triangles(const std::string& path,
                                          std::vector<std::string>* warnings) {
    const GltfDocument doc = GltfDocument::load(path, warnings);
    std::vector<Triangle> out = gltf_triangles(doc, gltf_rest_pose(doc));
    if (out.empty()) {
        fail(path, "no triangles in scene " + std::to_string(doc.scene_index()));
    }
    return out;
}

}  // namespace reel
