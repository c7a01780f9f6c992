#pragma once
// The importer's materials, textures and images: the base colour (with KHR_texture_transform),
// emissive (KHR_materials_emissive_strength), KHR_materials_unlit, EXT_texture_webp's source;
// images stay encoded (the renderer decodes them).
#include <functional>
#include <string>

#include "core/model.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// `g` has passed validation; `warn` takes messages without the file prefix.
void readMaterials(const tinygltf::Model& g, Model& out, const std::function<void(const std::string&)>& warn);

}  // namespace skin::gltf
