#pragma once
// Checks on the raw document before tinygltf parses it: the GLB container, the JSON syntax and
// shape (required properties, types, empty arrays), URIs, extension declarations, and the few
// references that tinygltf itself checks with messages that name no place. It also repairs two
// things tinygltf refuses although glTF allows them: placeholder buffers without a uri (filled
// with zeros) and integers written with a fraction part (1.0); and it takes a Draco primitive's
// indices out of tinygltf's sight. Both are undone after parsing (`fixups`, see decompress.h).
#include <string>
#include <vector>

#include "core/gltf/decompress.h"
#include "core/gltf/safe_fs.h"
#include "core/util/result.h"

namespace skin::gltf {

// `bytes` is the whole file (.gltf text or .glb) and may be rewritten. Returns the first fatal
// problem ("buffers[0].uri: ...") or an empty string; findings go to `warnings` (unprefixed).
std::string checkDocument(std::vector<unsigned char>& bytes, bool binary, const ResourceRoot& root,
                          Warnings& warnings, ParseFixups& fixups);

}  // namespace skin::gltf
