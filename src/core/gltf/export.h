#pragma once
// Writes a skinlab Model as glTF 2.0 (.glb when the path ends in .glb, else .gltf with an
// embedded buffer). Used for the rigs the project generates; saving edited files while keeping
// everything else they hold is the weight-painting issue's exporter.
#include <string>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

// Atomic: nothing at `path` changes unless the whole file was written.
Status exportGltf(const Model& model, const std::string& path);

}  // namespace skin
