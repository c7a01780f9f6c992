#pragma once
// What a VRM avatar adds to a glTF file (VRM 0.x `extensions.VRM`, VRM 1.0 `extensions.VRMC_vrm`),
// as plain data: the humanoid bone map (what motion retargeting needs), who made it, and what
// skinlab does not simulate (spring bones, node constraints). Filled by core/gltf/vrm.cpp.
#include <string>
#include <vector>

namespace skin {

enum class VrmVersion { None, V0, V1 };  // not a VRM; VRM 0.x; VRM 1.0

struct HumanBone {
  std::string name;  // VRM 1.0's camelCase name ("leftUpperArm"); 0.x thumbs are renamed to 1.0's
  int node = -1;
};

struct Avatar {
  VrmVersion version = VrmVersion::None;
  std::string specVersion;  // as the file gives it ("0.0", "1.0"), or ""
  // Valid bones only (node in range, each bone and each node once), in the specification's
  // order: hips first, then spine, chest, ... fingers last.
  std::vector<HumanBone> humanBones;
  std::string title, author, licence;  // meta: 0.x title/author/licenseName, 1.0 name/authors/licenseUrl

  // Not simulated by skinlab: the joints keep the pose they are given.
  int springChains = 0;    // 0.x: the roots of secondaryAnimation.boneGroups; 1.0: springs
  int springJoints = 0;    // joints those chains move (0.x: the roots and their descendants)
  int colliders = 0;       // sphere and capsule colliders
  int constraints = 0;     // nodes with VRMC_node_constraint
  // One line each for what is not simulated, for the inspector (the importer also warns with them).
  std::vector<std::string> notSimulated;

  bool isVrm() const { return version != VrmVersion::None; }
  // The node of a bone ("hips", "leftUpperArm"), or -1.
  int nodeOf(const std::string& bone) const;
  // The bone of a node, or nullptr.
  const std::string* boneOf(int node) const;
};

// "VRM 0.x", "VRM 1.0", or "" for a file that is no VRM.
const char* vrmVersionName(VrmVersion v);

}  // namespace skin
