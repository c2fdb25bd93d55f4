#pragma once
// Which glTF extensions reel reads, and what it says about the others: an unsupported extension
// in extensionsRequired is an error (glTF 2.0 section 3.12: a loader must not show a file it
// cannot read correctly); any other unsupported extension is ignored with one warning.

#include <string>
#include <vector>

#include "sequences/gltf_mesh.h"

namespace reel {

// The extensions reel implements: KHR_lights_punctual, KHR_materials_transmission,
// KHR_materials_ior, KHR_materials_emissive_strength and KHR_mesh_quantization (the accessor
// reader decodes quantized attributes).
const std::vector<std::string>& supported_gltf_extensions();

// The file's extensionsUsed that reel does not implement, in the file's order.
std::vector<std::string> ignored_gltf_extensions(const GltfDocument& doc);

// Throws reel::Error naming the file and the extensions when extensionsRequired lists one that
// reel does not implement; otherwise appends one warning naming the ignored extensions, if
// any, to `warnings` (when not null).
void check_gltf_extensions(const GltfDocument& doc, std::vector<std::string>* warnings);

}  // namespace reel
