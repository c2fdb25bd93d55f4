#pragma once
// glTF materials as reel's Whitted materials (frame_scene.h), and the textures they use.
//
// - base_color: baseColorFactor (linear RGB; alpha is ignored). baseColorTexture is decoded
//   to linear RGBA (sRGB transfer removed) and multiplies base_color where UVs exist.
// - mirror: metallic * (1 - roughness). A perfect mirror is the smooth limit of a metal; a
//   rough metal (roughness 1, the glTF default) scatters broadly, which Lambert approximates
//   better than a mirror. With a metallicRoughnessTexture both factors are scaled by the
//   texture's mean (B for metallic, G for roughness): reel does not sample that texture.
// - emission: emissiveFactor * KHR_materials_emissive_strength, scaled by the mean colour of
//   the emissiveTexture when there is one (not sampled per pixel either).
// - transmission: KHR_materials_transmission's transmissionFactor (times the mean R of its
//   transmissionTexture); ior: KHR_materials_ior (1.5 when absent).
// Textures read through TEXCOORD_0 only; KHR_texture_transform and other extensions are
// reported by gltf_extensions.h.

#include <vector>

#include "sequences/frame_scene.h"
#include "sequences/gltf_mesh.h"

namespace reel {

struct GltfMaterials {
    // The file's materials in order, then the glTF default material (white, metallic 1,
    // roughness 1), which primitives without a material use (GltfGeometry::default_material_id).
    std::vector<Material> materials;
    std::vector<TexturePtr> textures;  // decoded base colour textures, see
                                       // Material::base_color_texture
};

// Reads every material. A texture whose image cannot be decoded (a missing file, a corrupt
// one, a format stb_image does not read) is a reel::Error naming the file, the image and its
// URI or bufferView; with BrokenTextures::skip it is left out instead, with one warning per
// image. Texture sets other than TEXCOORD_0 and MIRRORED_REPEAT wrapping (read as REPEAT) are
// warnings too. A texture or image index that does not exist is always an Error.
GltfMaterials read_gltf_materials(const GltfDocument& doc, std::vector<std::string>* warnings,
                                  BrokenTextures broken = BrokenTextures::error);

// Decodes image `image` of the document into linear RGBA floats, row 0 at the top. `srgb`
// removes the sRGB transfer from R, G and B (colour textures); data textures pass `false`.
// Errors are reel::Error naming the file and the image.
Texture decode_gltf_image(const GltfDocument& doc, int image, bool srgb);

}  // namespace reel
