#include "sequences/gltf_materials.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "kernels/host/error.h"
#include "sequences/encoded_image.h"

namespace reel {
namespace {

double srgb_to_linear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A number from an extension object, or `fallback`.
double ext_number(const tinygltf::ExtensionMap& extensions, const char* extension, const char* key,
                  double fallback) {
    const auto e = extensions.find(extension);
    if (e == extensions.end() || !e->second.IsObject() || !e->second.Has(key)) return fallback;
    const tinygltf::Value& v = e->second.Get(key);
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// The texture index of an extension's texture-info object, or -1.
int ext_texture(const tinygltf::ExtensionMap& extensions, const char* extension, const char* key) {
    const auto e = extensions.find(extension);
    if (e == extensions.end() || !e->second.IsObject() || !e->second.Has(key)) return -1;
    const tinygltf::Value& info = e->second.Get(key);
    if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsNumber()) return -1;
    return info.Get("index").GetNumberAsInt();
}

glm::vec3 mean_rgb(const Texture& t) {
    glm::dvec3 sum(0.0);
    const std::size_t n = static_cast<std::size_t>(t.width) * t.height;
    for (std::size_t i = 0; i < n; ++i) {
        sum += glm::dvec3(t.rgba[4 * i], t.rgba[4 * i + 1], t.rgba[4 * i + 2]);
    }
    return n == 0 ? glm::vec3(1.0f) : glm::vec3(sum / double(n));
}

class MaterialReader {
  public:
    MaterialReader(const GltfDocument& doc, BrokenTextures broken,
                   std::vector<std::string>* warnings)
        : doc_(doc), model_(doc.model()), broken_(broken), warnings_(warnings) {}

    Material read(const tinygltf::Material& in, int index) {
        const std::string where = "material " + std::to_string(index);
        Material m;
        m.name = in.name.empty() ? where : in.name;
        const tinygltf::PbrMetallicRoughness& pbr = in.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() >= 3) {
            m.base_color = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
        }
        if (pbr.baseColorTexture.index >= 0) {
            check_tex_coord(pbr.baseColorTexture.texCoord, where + " baseColorTexture");
            m.base_color_texture =
                base_color_texture(pbr.baseColorTexture.index, where + " baseColorTexture");
        }
        double metallic = pbr.metallicFactor, roughness = pbr.roughnessFactor;
        if (const Texture* t = data_texture(pbr.metallicRoughnessTexture.index, false,
                                            where + " metallicRoughnessTexture")) {
            const glm::vec3 mean = mean_rgb(*t);
            roughness *= mean.g;  // glTF packs roughness in G and metalness in B
            metallic *= mean.b;
        }
        m.mirror = static_cast<float>(std::clamp(metallic * (1.0 - roughness), 0.0, 1.0));

        glm::dvec3 emission(0.0);
        if (in.emissiveFactor.size() >= 3) {
            emission = {in.emissiveFactor[0], in.emissiveFactor[1], in.emissiveFactor[2]};
        }
        if (const Texture* t =
                data_texture(in.emissiveTexture.index, true, where + " emissiveTexture")) {
            emission *= glm::dvec3(mean_rgb(*t));
        }
        emission *=
            ext_number(in.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
        m.emission = glm::vec3(emission);

        double transmission =
            ext_number(in.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0);
        const int tt =
            ext_texture(in.extensions, "KHR_materials_transmission", "transmissionTexture");
        if (const Texture* t = data_texture(tt, false, where + " transmissionTexture"))
            transmission *= mean_rgb(*t).r;
        m.transmission = static_cast<float>(std::clamp(transmission, 0.0, 1.0));
        m.ior = static_cast<float>(ext_number(in.extensions, "KHR_materials_ior", "ior", 1.5));
        return m;
    }

    std::vector<TexturePtr> take_textures() { return std::move(textures_); }

  private:
    void warn(const std::string& what) {
        if (warnings_ != nullptr) warnings_->push_back(doc_.path() + ": " + what);
    }

    void check_tex_coord(int tex_coord, const std::string& where) {
        if (tex_coord > 0) {
            warn(where + " uses TEXCOORD_" + std::to_string(tex_coord) +
                 "; reel reads TEXCOORD_0 instead");
        }
    }

    const tinygltf::Texture& texture(int index, const std::string& where) const {
        if (index >= static_cast<int>(model_.textures.size())) {
            throw Error(FileLoc{doc_.path()},
                        where + ": texture " + std::to_string(index) + " does not exist");
        }
        return model_.textures[index];
    }

    // Decodes the image of texture `index`. An image that cannot be decoded is an Error, or
    // with BrokenTextures::skip nothing, with one warning per image however many textures
    // and materials use it (a warning per use would bury the other warnings).
    std::optional<Texture> decode(int index, bool srgb, const std::string& where) {
        const tinygltf::Texture& tex = texture(index, where);
        if (tex.source < 0) {
            warn(where + ": texture " + std::to_string(index) +
                 " has no image reel can read; left out");
            return std::nullopt;
        }
        // Checked here, not left to decode_gltf_image: a missing image is a broken file,
        // never a texture to skip.
        if (tex.source >= static_cast<int>(model_.images.size())) {
            throw Error(FileLoc{doc_.path()},
                        where + ": texture " + std::to_string(index) + " uses image " +
                            std::to_string(tex.source) + ", which does not exist (" +
                            std::to_string(model_.images.size()) + " images)");
        }
        if (broken_images_.count(tex.source) != 0) return std::nullopt;
        try {
            return decode_gltf_image(doc_, tex.source, srgb);
        } catch (const InternalError&) {
            throw;
        } catch (const Error& e) {
            // decode_gltf_image names the file first ("<path>: image 0 ..."); keep the rest.
            const std::string problem = std::string(e.what()).substr(doc_.path().size() + 2);
            if (broken_ == BrokenTextures::error) {
                throw Error(FileLoc{doc_.path()},
                            problem + "; " + where +
                                " uses it (a job with textures: skip-broken draws without it)");
            }
            broken_images_.insert(tex.source);
            warn(problem + "; drawn without it (first used by " + where + ")");
            return std::nullopt;
        }
    }

    int base_color_texture(int index, const std::string& where) {
        if (const auto it = slots_.find(index); it != slots_.end()) return it->second;
        std::optional<Texture> t = decode(index, true, where);
        int slot = -1;
        if (t) {
            const tinygltf::Texture& tex = texture(index, where);
            if (tex.sampler >= 0 && tex.sampler < static_cast<int>(model_.samplers.size())) {
                const tinygltf::Sampler& s = model_.samplers[tex.sampler];
                t->repeat_s = s.wrapS != TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
                t->repeat_t = s.wrapT != TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
                if (s.wrapS == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ||
                    s.wrapT == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) {
                    warn("sampler " + std::to_string(tex.sampler) +
                         ": MIRRORED_REPEAT is read as REPEAT");
                }
            }
            slot = static_cast<int>(textures_.size());
            textures_.push_back(std::make_shared<const Texture>(std::move(*t)));
        }
        slots_[index] = slot;
        return slot;
    }

    // A texture whose mean scales a factor; decoded once per (texture, srgb).
    const Texture* data_texture(int index, bool srgb, const std::string& where) {
        if (index < 0) return nullptr;
        const auto key = std::make_pair(index, srgb);
        if (const auto it = data_.find(key); it != data_.end())
            return it->second ? &*it->second : nullptr;
        std::optional<Texture>& slot = data_[key];
        slot = decode(index, srgb, where);
        return slot ? &*slot : nullptr;
    }

    const GltfDocument& doc_;
    const tinygltf::Model& model_;
    BrokenTextures broken_;
    std::vector<std::string>* warnings_;
    std::set<int> broken_images_;  // images that failed to decode, each warned about once
    std::vector<TexturePtr> textures_;
    std::map<int, int> slots_;  // glTF texture -> index into textures_ (-1: not decodable)
    std::map<std::pair<int, bool>, std::optional<Texture>> data_;
};

// Where an image's bytes come from, for messages: its URI, its bufferView, or for a data URI
// (whose text can be megabytes of base64) only its type and decoded size. tinygltf keeps `uri`
// for external files only, and sets mimeType from a data URI's header.
std::string image_source(const tinygltf::Image& in) {
    if (!in.uri.empty() && in.uri.rfind("data:", 0) != 0) return in.uri;
    const std::string type = in.mimeType.empty() ? "" : in.mimeType + ", ";
    const std::string size = std::to_string(in.image.size()) + " bytes";
    if (in.bufferView >= 0)
        return "bufferView " + std::to_string(in.bufferView) + ", " + type + size;
    return "data URI, " + type + size;
}

}  // namespace

Texture decode_gltf_image(const GltfDocument& doc, int image, bool srgb) {
    const tinygltf::Model& model = doc.model();
    if (image < 0 || image >= static_cast<int>(model.images.size())) {
        throw Error(FileLoc{doc.path()}, "image " + std::to_string(image) + " does not exist");
    }
    const tinygltf::Image& in = model.images[image];
    const std::string what = "image " + std::to_string(image) + " (" + image_source(in) + ")";
    tinygltf::Image decoded;
    const tinygltf::Image* img = &in;
    if (in.as_is || in.width <= 0) {
        if (!in.image.empty()) {
            if (const auto problem = encoded_image_problem(in.image.data(), in.image.size()))
                throw Error(FileLoc{doc.path()}, what + " " + *problem);
        }
        // tinygltf keeps the URI of an external file it could not read, with no bytes.
        if (in.image.empty() && !in.uri.empty())
            throw Error(FileLoc{doc.path()}, what + " cannot be read (a missing or empty file)");
        std::string err, warn;
        if (in.image.empty() ||
            !tinygltf::LoadImageData(&decoded, image, &err, &warn, 0, 0, in.image.data(),
                                     static_cast<int>(in.image.size()), nullptr)) {
            throw Error(FileLoc{doc.path()}, what + " cannot be decoded");
        }
        img = &decoded;
    }
    const int c = img->component;
    const int bytes = img->bits == 16 ? 2 : 1;
    const std::size_t n = static_cast<std::size_t>(img->width) * img->height;
    if (c < 1 || c > 4 || img->width <= 0 || img->height <= 0 ||
        img->image.size() < n * c * bytes) {
        throw Error(FileLoc{doc.path()}, what + " has an unsupported pixel layout");
    }
    std::array<float, 256> lut8;
    for (int i = 0; i < 256; ++i) {
        lut8[i] = static_cast<float>(srgb ? srgb_to_linear(i / 255.0) : i / 255.0);
    }
    Texture t;
    t.width = img->width;
    t.height = img->height;
    t.rgba.resize(4 * n);
    const unsigned char* p = img->image.data();
    for (std::size_t i = 0; i < n; ++i) {
        float px[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        for (int k = 0; k < c; ++k) {
            const std::size_t at = (i * c + k) * bytes;
            const bool colour = k < 3 && !(c == 2 && k == 1);  // grey+alpha: k 1 is alpha
            if (bytes == 1) {
                px[k] = colour ? lut8[p[at]] : p[at] / 255.0f;
            } else {
                const double v = (p[at] | (p[at + 1] << 8)) / 65535.0;
                px[k] = static_cast<float>(colour && srgb ? srgb_to_linear(v) : v);
            }
        }
        if (c <= 2) {  // grey (+ alpha)
            px[3] = c == 2 ? px[1] : 1.0f;
            px[1] = px[2] = px[0];
        }
        std::copy(px, px + 4, &t.rgba[4 * i]);
    }
    return t;
}

GltfMaterials read_gltf_materials(const GltfDocument& doc, std::vector<std::string>* warnings,
                                  BrokenTextures broken) {
    MaterialReader reader(doc, broken, warnings);
    GltfMaterials out;
    const std::vector<tinygltf::Material>& all = doc.model().materials;
    for (std::size_t i = 0; i < all.size(); ++i) {
        out.materials.push_back(reader.read(all[i], static_cast<int>(i)));
    }
    out.materials.push_back(reader.read(tinygltf::Material(), -1));
    out.materials.back().name = "glTF default";
    out.textures = reader.take_textures();
    return out;
}

}  // namespace reel
