#pragma once
// The importer's decompression stage: after tinygltf has parsed the document and before
// validation, every EXT_meshopt_compression bufferView is decoded into the bytes it stands for
// and every KHR_draco_mesh_compression primitive into plain accessors, so that the rest of the
// importer reads an ordinary uncompressed document.
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// What the document check hid from tinygltf, which refuses two legal things: a Draco primitive's
// indices accessor without a bufferView (taken out of the JSON, put back here), and a buffer
// without a uri (a placeholder, or a meshopt fallback: tinygltf sees one byte, and here it gets
// its declared length of zeros).
struct DeferredIndices {
  size_t mesh = 0, primitive = 0;
  int accessor = -1;
};
struct PlaceholderBuffer {
  size_t buffer = 0;
  uint64_t byteLength = 0;
};
struct ParseFixups {
  std::vector<DeferredIndices> dracoIndices;
  std::vector<PlaceholderBuffer> placeholders;
};

// Returns the first fatal problem ("meshes[0].primitives[2].extensions.KHR_draco_mesh_compression:
// ...") or empty; `decoded` lists the compression extensions that were decoded.
std::string decompress(tinygltf::Model& m, const ParseFixups& fixups, Warnings& warnings,
                       std::vector<std::string>& decoded);

}  // namespace skin::gltf
