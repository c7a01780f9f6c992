#pragma once
// The one bounds-checked way to read glTF accessor data (internal to the importer).
// Every size is computed in 64 bits before anything is touched; sparse substitution and
// accessors without a bufferView are handled here so callers never see the difference.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace skin::gltf {

int componentsOf(int tinygltfType);      // SCALAR 1 ... MAT4 16; 0 if unknown
int componentBytes(int componentType);   // 1, 2, 4; 0 if unknown
const char* typeName(int tinygltfType);
const char* componentTypeName(int componentType);
uint64_t elementBytes(int tinygltfType, int componentType);  // with matrix column padding
uint64_t lastElementBytes(int tinygltfType, int componentType);  // without the trailing padding

// Empty when accessors[index] can be read safely; otherwise the reason, prefixed "accessors[i]".
std::string checkAccessor(const tinygltf::Model& m, int index);

// Reads every component as float; normalized integers map to [0,1] / [-1,1] per the spec.
std::string readFloats(const tinygltf::Model& m, int index, std::vector<float>& out);
// Reads unsigned integer components (UNSIGNED_BYTE / SHORT / INT only).
std::string readUints(const tinygltf::Model& m, int index, std::vector<uint32_t>& out);

}  // namespace skin::gltf
