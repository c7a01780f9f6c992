#pragma once
// Decoding one KHR_draco_mesh_compression primitive with Debian's libdraco: plain bytes in,
// plain arrays out, in the component types the glTF accessors declare. Nothing of Draco leaks
// past this file.
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::gltf {

struct DracoAttributeRequest {
  std::string name;   // "POSITION", "JOINTS_0" ... (for messages)
  int64_t dracoId;    // the unique id the extension's attribute map gives
  int componentType;  // glTF component type of the accessor (5120 ... 5126)
  int components;     // 1 ... 16 (SCALAR ... MAT4)
};

struct DracoPrimitive {
  uint32_t points = 0;                           // vertices
  std::vector<uint32_t> indices;                 // a triangle list, 3 per face
  std::vector<std::vector<unsigned char>> data;  // per request: points x components of its type, tightly packed
};

Result<DracoPrimitive> decodeDraco(const unsigned char* bytes, size_t length,
                                   const std::vector<DracoAttributeRequest>& attributes);

}  // namespace skin::gltf
