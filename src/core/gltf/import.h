#pragma once
// glTF 2.0 import (.gltf with external or data-URI buffers, .glb) into skinlab's own types.
// Every message names the file and the place in it; nothing in a file may crash, hang, or
// read outside the model's folder.
#include <string>

#include "core/gltf/safe_fs.h"
#include "core/model.h"
#include "core/util/result.h"

namespace skin {

// Warnings (renormalised weights, dropped animations, ...) are appended to `warnings`, each
// prefixed with the file name like the error is.
Result<Model> importGltf(const std::string& path, Warnings& warnings);

// The same from bytes already in memory, with every file the document names (buffers, images)
// served from `files` (keys relative to the document's folder); the disk is never touched. For the
// fuzzer and for tests; `name` is the file name messages use and the model's path ends in.
Result<Model> importGltfFromMemory(const std::string& name, std::vector<unsigned char> bytes, const MemoryFiles& files,
                                   Warnings& warnings);

}  // namespace skin
