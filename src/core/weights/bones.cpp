#include "core/weights/bones.h"

#include <algorithm>

#include "core/mesh/bounds.h"

namespace skin::weights {

std::vector<Bone> skinBones(const Model& model, const Skin& skin, const BoneOptions& options) {
  const size_t n = skin.joints.size();
  std::vector<glm::vec3> at(n);
  for (size_t j = 0; j < n; ++j) at[j] = glm::vec3(glm::inverse(skin.inverseBind[j])[3]);
  // Parent and children within the skin (a joint's nearest ancestor that is a joint of it).
  std::vector<int> parent(n, -1);
  std::vector<std::vector<int>> children(n);
  for (size_t j = 0; j < n; ++j) {
    for (int p = model.nodes[skin.joints[j]].parent; p >= 0 && parent[j] < 0; p = model.nodes[p].parent)
      parent[j] = skinSlotOf(skin, p);
    if (parent[j] >= 0) children[parent[j]].push_back(static_cast<int>(j));
  }
  const float size = std::max(boundsOf(at).diagonal(), 1e-6f);
  std::vector<Bone> bones(n);
  for (size_t j = 0; j < n; ++j) {
    Bone& b = bones[j];
    b.joint = static_cast<int>(j);
    b.head = at[j];
    if (auto c = options.childChoice.find(static_cast<int>(j)); c != options.childChoice.end() && c->second >= 0 &&
                                                                 c->second < static_cast<int>(n)) {
      b.tail = at[c->second];
    } else if (!children[j].empty()) {
      glm::vec3 sum(0.0f);
      for (int c2 : children[j]) sum += at[c2];
      b.tail = sum / static_cast<float>(children[j].size());
    }
    if (children[j].empty() || glm::length(b.tail - b.head) < 1e-6f * size) {
      // A leaf (or children on top of it): carry on the parent's direction.
      glm::vec3 dir(0, 1, 0);
      float length = 0.1f * size;
      if (parent[j] >= 0 && glm::length(at[j] - at[parent[j]]) > 1e-6f * size) {
        dir = glm::normalize(at[j] - at[parent[j]]);
        length = 0.5f * glm::length(at[j] - at[parent[j]]);
      }
      if (options.leafLength > 0) length = options.leafLength;
      b.tail = b.head + dir * length;
    }
  }
  return bones;
}

glm::vec3 closestOnBone(const Bone& b, const glm::vec3& p) {
  const glm::vec3 d = b.tail - b.head;
  const float len2 = glm::dot(d, d);
  if (len2 <= 0) return b.head;
  const float t = std::clamp(glm::dot(p - b.head, d) / len2, 0.0f, 1.0f);
  return b.head + d * t;
}

float distanceToBone(const Bone& b, const glm::vec3& p) { return glm::length(p - closestOnBone(b, p)); }

}  // namespace skin::weights
