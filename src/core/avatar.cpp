#include "core/avatar.h"

namespace skin {

int Avatar::nodeOf(const std::string& bone) const {
  for (const auto& b : humanBones)
    if (b.name == bone) return b.node;
  return -1;
}

const std::string* Avatar::boneOf(int node) const {
  for (const auto& b : humanBones)
    if (b.node == node) return &b.name;
  return nullptr;
}

const char* vrmVersionName(VrmVersion v) {
  switch (v) {
    case VrmVersion::V0: return "VRM 0.x";
    case VrmVersion::V1: return "VRM 1.0";
    case VrmVersion::None: break;
  }
  return "";
}

}  // namespace skin
