#include "app/ik_poles.h"

#include "app/joint_drag.h"
#include "app/viewport_input.h"

namespace skin::app {
namespace {

glm::vec3 at(const std::vector<glm::mat4>& world, int node) { return glm::vec3(world[node][3]); }

// The part of `p - root` off the line through root along unit `u`.
glm::vec3 offLine(glm::vec3 p, glm::vec3 root, glm::vec3 u) {
  const glm::vec3 d = p - root;
  return d - glm::dot(d, u) * u;
}

}  // namespace

std::optional<Limb> limbOf(const Model& model, int effector) {
  if (effector < 0 || effector >= static_cast<int>(model.nodes.size())) return std::nullopt;
  const int middle = model.nodes[effector].parent;
  const int root = middle >= 0 ? model.nodes[middle].parent : -1;
  if (root < 0) return std::nullopt;
  return Limb{root, middle, effector};
}

std::optional<glm::vec3> defaultPole(const ViewerState& s, int effector) {
  const auto limb = limbOf(s.doc.model, effector);
  if (!limb) return std::nullopt;
  const auto world = worldTransforms(s.doc.model, s.doc.pose);
  const glm::vec3 root = at(world, limb->root), middle = at(world, limb->middle), end = at(world, limb->effector);
  const float length = glm::length(middle - root) + glm::length(end - middle);
  if (length <= 0) return std::nullopt;
  const glm::vec3 u = glm::length(end - root) > 1e-9f ? glm::normalize(end - root) : glm::vec3(0, -1, 0);
  glm::vec3 bend = offLine(middle, root, u);
  if (glm::length(bend) < 1e-3f * length) {
    // Straight: the side the hinge bends it to; without a hinge, the model's front.
    bend = s.facing.front;
    if (const JointLimit* l = s.ik.limits.find(limb->middle); l && l->kind == LimitKind::Hinge) {
      // A small positive bend about the hinge moves the effector: the middle joint goes the
      // other way relative to the root-effector line.
      const glm::quat parent = decompose(world[s.doc.model.nodes[limb->middle].parent]).rotation;
      const glm::vec3 axis = parent * (s.doc.model.nodes[limb->middle].rest.rotation * l->axis);
      bend = -glm::cross(axis, end - middle);
    }
    bend = offLine(middle + bend, root, u) - offLine(middle, root, u);
    if (glm::length(bend) < 1e-9f) bend = glm::vec3(0, 0, 1);
  }
  return middle + glm::normalize(bend) * (0.5f * length);
}

std::optional<bool> middleOnPoleSide(const ViewerState& s, int effector) {
  const auto limb = limbOf(s.doc.model, effector);
  const auto pole = s.ik.poles.find(effector);
  if (!limb || pole == s.ik.poles.end()) return std::nullopt;
  const auto world = worldTransforms(s.doc.model, s.doc.pose);
  const glm::vec3 root = at(world, limb->root), end = at(world, limb->effector);
  if (glm::length(end - root) < 1e-9f) return std::nullopt;
  const glm::vec3 u = glm::normalize(end - root);
  return glm::dot(offLine(at(world, limb->middle), root, u), offLine(pole->second, root, u)) > 0;
}

std::optional<glm::vec2> selectedPolePixel(const ViewerState& s, const ui::ViewportRect& v) {
  if (s.tool != DragTool::Ik || s.paintMode) return std::nullopt;
  const auto pole = s.ik.poles.find(s.selected);
  if (pole == s.ik.poles.end()) return std::nullopt;
  return v.pos + projectToPixel(s.camera.camera(), v.size, pole->second);
}

}  // namespace skin::app
