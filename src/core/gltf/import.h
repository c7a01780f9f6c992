#pragma once
// glTF 2.0 import (.gltf with external or data-URI buffers, .glb) into skinlab's own types.
// Every message names the file and the place in it; nothing in a file may crash, hang, or
// read outside the model's folder.
#include <string>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

// Warnings (renormalised weights, dropped animations, ...) are appended to `warnings`, each
// prefixed with the file name like the error is.
Result<Model> importGltf(const std::string& path, Warnings& warnings);

}  // namespace skin
