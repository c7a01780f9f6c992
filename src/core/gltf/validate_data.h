#pragma once
// The checks of validate.cpp on the values themselves, once the structure is known to be sound:
// min/max against the data, non-finite values, unit normals, weights, strided animation data,
// joints outside the scene, image signatures. All are warnings: the data is readable, just not
// what the spec promises.
#include "core/util/result.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// Only after validateStructure's structural checks passed (every index and range is sound).
void checkData(const tinygltf::Model& m, Warnings& warnings);

}  // namespace skin::gltf
