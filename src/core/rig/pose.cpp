#include "core/rig/pose.h"

namespace skin {

Pose restPose(const Model& model) {
  Pose p;
  p.local.reserve(model.nodes.size());
  p.morphWeights.reserve(model.nodes.size());
  for (const auto& n : model.nodes) {
    p.local.push_back(n.rest);
    p.morphWeights.push_back(n.morphWeights);
  }
  return p;
}

namespace {
// A node that is never posed away from the file keeps its exact matrix (shear included).
glm::mat4 localMatrix(const Model& model, const Pose& pose, int n) {
  const Node& node = model.nodes[n];
  if (node.hadMatrix && pose.local[n] == node.rest) return node.restMatrix;
  return toMatrix(pose.local[n]);
}
}  // namespace

std::vector<glm::mat4> worldTransforms(const Model& model, const Pose& pose) {
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
  for (int n : model.nodeOrder) {
    int parent = model.nodes[n].parent;
    glm::mat4 local = localMatrix(model, pose, n);
    world[n] = parent >= 0 ? world[parent] * local : local;
  }
  return world;
}

void updateSubtree(const Model& model, const Pose& pose, int node, std::vector<glm::mat4>& world) {
  std::vector<int> stack{node};
  while (!stack.empty()) {
    int n = stack.back();
    stack.pop_back();
    int parent = model.nodes[n].parent;
    glm::mat4 local = localMatrix(model, pose, n);
    world[n] = parent >= 0 ? world[parent] * local : local;
    for (int c : model.nodes[n].children) stack.push_back(c);
  }
}

std::vector<glm::mat4> jointMatrices(const Model& model, int skinIndex, const std::vector<glm::mat4>& world) {
  const Skin& s = model.skins[skinIndex];
  std::vector<glm::mat4> out(s.joints.size() + 1);
  for (size_t j = 0; j < s.joints.size(); ++j) out[j] = world[s.joints[j]] * s.inverseBind[j];
  out.back() = out[s.root];
  return out;
}

Pose bindPose(const Model& model, int skinIndex) {
  Pose pose = restPose(model);
  const Skin& s = model.skins[skinIndex];
  std::vector<glm::mat4> world = worldTransforms(model, pose);
  std::vector<int> jointOf(model.nodes.size(), -1);
  for (size_t j = 0; j < s.joints.size(); ++j) jointOf[s.joints[j]] = static_cast<int>(j);
  // Parents before children, so each joint's parent world transform is final when it is used.
  for (int n : model.nodeOrder) {
    int parent = model.nodes[n].parent;
    glm::mat4 parentWorld = parent >= 0 ? world[parent] : glm::mat4(1.0f);
    if (jointOf[n] >= 0) {
      glm::mat4 target = glm::inverse(s.inverseBind[jointOf[n]]);
      pose.local[n] = decompose(glm::inverse(parentWorld) * target);
    }
    world[n] = parentWorld * localMatrix(model, pose, n);
  }
  return pose;
}

int findRootJoint(const Model& model, const Skin& s, std::vector<int>* roots) {
  std::vector<char> isJoint(model.nodes.size(), 0);
  for (int j : s.joints) isJoint[j] = 1;
  // Whether any ancestor is a joint, filled parents first: linear even for a deep hierarchy.
  std::vector<char> underJoint(model.nodes.size(), 0);
  for (int n : model.nodeOrder) {
    int p = model.nodes[n].parent;
    underJoint[n] = p >= 0 && (isJoint[p] || underJoint[p]);
  }
  int first = -1;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    if (underJoint[s.joints[j]]) continue;
    if (first < 0) first = static_cast<int>(j);
    if (roots) roots->push_back(static_cast<int>(j));
  }
  return first < 0 ? 0 : first;
}

void setLocal(Pose& pose, int node, const Trs& trs) {
  pose.local[node] = trs;
  pose.local[node].rotation = safeNormalize(trs.rotation);
}

void setRotation(Pose& pose, int node, const glm::quat& rotation) { pose.local[node].rotation = safeNormalize(rotation); }

std::vector<char> posableNodes(const Model& model) {
  std::vector<char> posable(model.nodes.size(), 0);
  auto markWithAncestors = [&](int n) {
    for (; n >= 0 && !posable[n]; n = model.nodes[n].parent) posable[n] = 1;
  };
  for (const auto& skin : model.skins)
    for (int j : skin.joints) markWithAncestors(j);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const Node& node = model.nodes[n];
    if (node.mesh < 0) continue;
    bool rigid = node.skin < 0;
    for (const auto& p : model.meshes[node.mesh].primitives) rigid = rigid || !p.influences;
    if (rigid) markWithAncestors(static_cast<int>(n));
  }
  return posable;
}

}  // namespace skin
