#pragma once
// VRM avatars (.vrm: a GLB with VRM 0.x `extensions.VRM` or VRM 1.0 `extensions.VRMC_vrm`): the
// humanoid bone map, the meta (title, author, licence), and a count of what skinlab does not
// simulate (spring bones, node constraints) or draw as written (MToon materials). Nothing here
// fails an import: every problem is a warning that names the place in the file.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/util/result.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// The extensions this file reads (extensionsUsed may name them without a warning):
// VRM, VRMC_vrm, VRMC_springBone, VRMC_node_constraint, VRMC_materials_mtoon.
const std::vector<std::string>& vrmExtensions();

// The humanoid bone names of VRM 1.0 in the specification's order (hips ... rightLittleDistal).
const std::vector<std::string>& vrmHumanBoneNames();

// Fills model.avatar from the document's VRM extensions (model.nodes must already be filled:
// spring chains count the nodes below their roots). Warnings are prefixed with "FILE: ".
void readVrm(const tinygltf::Model& g, const std::string& file, Model& model, Warnings& warnings);

}  // namespace skin::gltf
