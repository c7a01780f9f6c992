#pragma once
// Structural validation of a parsed glTF document, beyond the little tinygltf checks: every
// index in range, the node hierarchy a forest, accessor byte ranges, attribute formats, skin
// and animation semantics. Data-dependent checks (JOINTS values, weights, key times) happen
// while the importer reads the data.
#include <string>

#include "core/util/result.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// Returns the first fatal problem ("nodes[3].children[1]: node 9 does not exist ...") or an empty
// string; non-fatal findings go to `warnings` (without the file prefix).
std::string validateStructure(const tinygltf::Model& m, Warnings& warnings);

}  // namespace skin::gltf
