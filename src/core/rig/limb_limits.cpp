#include "core/rig/limb_limits.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace skin {
namespace {

glm::vec3 at(const std::vector<glm::mat4>& world, int n) { return glm::vec3(world[n][3]); }

bool invertible(const glm::mat3& m) {
  const float det = glm::determinant(m);
  return det != 0 && std::isfinite(det) && std::isfinite(1 / det);
}

// Below this bend a limb counts as straight: its plane is then float noise or a modeller's
// accident, and the facing says more.
const float kStraight = std::sin(glm::radians(5.0f));

}  // namespace

glm::mat3 worldFromRestFrame(const Model& model, const std::vector<glm::mat4>& world, int joint) {
  const int parent = model.nodes[joint].parent;
  const glm::mat3 parentLinear = parent >= 0 ? glm::mat3(world[parent]) : glm::mat3(1.0f);
  return parentLinear * glm::mat3_cast(model.nodes[joint].rest.rotation);
}

std::optional<LimbHinge> inferLimbHinge(const Model& model, const std::vector<glm::mat4>& world, int middle,
                                        const glm::vec3& upper, const glm::vec3& end, const glm::vec3& flexToward,
                                        const HingeRange& range) {
  const glm::mat3 worldFromFrame = worldFromRestFrame(model, world, middle);
  if (!invertible(worldFromFrame)) return std::nullopt;
  const glm::mat3 frameFromWorld = glm::inverse(worldFromFrame);
  const glm::vec3 upperWorld = at(world, middle) - upper, lowerWorld = end - at(world, middle);
  const float scale = std::max(glm::length(upperWorld), glm::length(lowerWorld));
  if (!(glm::length(upperWorld) > 1e-6f * scale) || !(glm::length(lowerWorld) > 1e-6f * scale) ||
      !(glm::length(flexToward) > 0))
    return std::nullopt;
  // In the frame the offset turns in: the bones and the way to flex.
  const glm::vec3 u = glm::normalize(frameFromWorld * upperWorld), l = glm::normalize(frameFromWorld * lowerWorld);
  const glm::vec3 f = glm::normalize(frameFromWorld * flexToward);
  LimbHinge out;
  glm::vec3 axis(0);
  const glm::vec3 bend = glm::cross(u, l);
  if (glm::length(bend) > kStraight) {
    // Which way the lower bone leaves the upper bone's line, against the way a flexion goes from
    // that line: the same way, the limb is flexed at rest (the hinge continues its bend); the
    // other way, hyper-extended (it bends back); sideways (an elbow bent toward the body in a
    // T-pose), the plane is no hinge plane to trust and the facing decides.
    const glm::vec3 lAcross = glm::normalize(l - glm::dot(l, u) * u), fAcross = f - glm::dot(f, u) * u;
    const float side = glm::length(fAcross) > 1e-3f ? glm::dot(lAcross, glm::normalize(fAcross)) : 0.0f;
    if (std::abs(side) >= 0.25f) {
      axis = glm::normalize(bend) * (side > 0 ? 1.0f : -1.0f);
      out.from = HingeAxisFrom::RestBend;
    }
  }
  if (axis == glm::vec3(0)) {
    const glm::vec3 c = glm::cross(l, f);  // turning l about l x f moves it toward f
    if (glm::length(c) < 1e-3f) return std::nullopt;  // the limb points the way it should flex
    axis = glm::normalize(c);
    // In the world too (the frame is not orthonormal under a non-uniform scale).
    if (glm::dot(worldFromFrame * glm::cross(axis, frameFromWorld * lowerWorld), flexToward) < 0) axis = -axis;
    out.from = HingeAxisFrom::Facing;
  }
  // The rest's flexion: the signed angle from the upper bone's direction to the lower one's.
  out.restFlexion = std::atan2(glm::dot(glm::cross(u, l), axis), glm::dot(u, l));
  const float pi = glm::pi<float>();
  const float lo = glm::clamp(std::min(0.0f, -range.hyperExtension - out.restFlexion), -pi, 0.0f);
  const float hi = glm::clamp(std::max(0.0f, range.maxFlexion - out.restFlexion), 0.0f, pi);
  out.limit = JointLimit::hinge(axis, lo, hi);
  out.worldAxis = glm::normalize(worldFromFrame * axis);
  return out;
}

std::optional<JointLimit> inferConeLimit(const Model& model, const std::vector<glm::mat4>& world, int joint,
                                         const glm::vec3& boneDirection, float swing, float twist) {
  const glm::mat3 worldFromFrame = worldFromRestFrame(model, world, joint);
  if (!invertible(worldFromFrame) || !(glm::length(boneDirection) > 0)) return std::nullopt;
  const glm::vec3 d = glm::inverse(worldFromFrame) * boneDirection;
  if (!(glm::length(d) > 0) || !std::isfinite(glm::length(d))) return std::nullopt;
  return JointLimit::cone(glm::normalize(d), swing, -twist, twist);
}

}  // namespace skin
