#include "core/rig/joint_limits.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skin {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// q or -q, whichever has w >= 0: the same rotation, with angles in [-pi, pi].
glm::quat shortest(const glm::quat& q) { return q.w < 0 ? -q : q; }

// Distance between two angles around the circle.
float circleDistance(float a, float b) {
  const float d = std::fmod(std::abs(a - b), 2 * kPi);
  return std::min(d, 2 * kPi - d);
}

// `a` when inside [lo, hi], else the end nearer around the circle (a hinge at -170 degrees with a
// range of [-5, 150] is 40 degrees past 150, not 165 short of -5).
float clampAngle(float a, float lo, float hi) {
  if (a >= lo && a <= hi) return a;
  return circleDistance(a, lo) <= circleDistance(a, hi) ? lo : hi;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
  const float l = glm::length(v);
  return l > 1e-12f && std::isfinite(l) ? v / l : fallback;
}

// The angle of a rotation, accurate near 0 (acos of a dot product is not: below ~3e-4 radians
// cos rounds to 1 in float).
float rotationAngle(const glm::quat& q) {
  const glm::quat s = shortest(q);
  return 2 * std::atan2(glm::length(glm::vec3(s.x, s.y, s.z)), s.w);
}

}  // namespace

JointLimit JointLimit::hinge(const glm::vec3& axis, float minAngle, float maxAngle) {
  JointLimit l;
  l.kind = LimitKind::Hinge;
  l.axis = unitOr(axis, {1, 0, 0});
  l.minAngle = minAngle;
  l.maxAngle = maxAngle;
  return l;
}

JointLimit JointLimit::cone(const glm::vec3& twistAxis, float swing, float minTwist, float maxTwist) {
  JointLimit l;
  l.kind = LimitKind::Cone;
  l.axis = unitOr(twistAxis, {0, 1, 0});
  l.swing = swing;
  l.minTwist = minTwist;
  l.maxTwist = maxTwist;
  return l;
}

std::optional<std::string> invalidLimit(const JointLimit& l) {
  if (l.kind == LimitKind::None) return std::nullopt;
  if (!finite(l.axis) || !(glm::length(l.axis) > 1e-6f)) return "the axis is zero or not finite";
  auto range = [](float lo, float hi, const char* what) -> std::optional<std::string> {
    const float slack = 1e-4f;  // pi written with a few digits
    if (!std::isfinite(lo) || !std::isfinite(hi)) return std::string(what) + " not finite";
    if (lo > hi) return std::string(what) + ": min > max";
    if (lo < -kPi - slack || hi > kPi + slack) return std::string(what) + " outside [-pi, pi]";
    return std::nullopt;
  };
  if (l.kind == LimitKind::Hinge) return range(l.minAngle, l.maxAngle, "the angle range");
  if (!std::isfinite(l.swing) || l.swing < 0 || l.swing > kPi + 1e-4f) return "the swing is outside [0, pi]";
  return range(l.minTwist, l.maxTwist, "the twist range");
}

float twistAngle(const glm::quat& q, const glm::vec3& axis) {
  const glm::quat s = shortest(q);
  const float along = glm::dot(glm::vec3(s.x, s.y, s.z), axis);
  // A half turn about a perpendicular axis has w = along = 0: every twist is as good.
  if (along * along + s.w * s.w < 1e-12f) return 0;
  return 2 * std::atan2(along, s.w);
}

glm::quat clampToLimit(const JointLimit& l, const glm::quat& rest, const glm::quat& local) {
  if (l.kind == LimitKind::None) return local;
  const glm::quat offset = shortest(safeNormalize(glm::inverse(rest) * local));
  const glm::vec3 axis = unitOr(l.axis, {1, 0, 0});
  const float twist = twistAngle(offset, axis);
  // offset = swing * twist; the swing (about an axis perpendicular to `axis`) is what moves the
  // bone's direction, the twist what rolls it.
  const glm::quat swing = shortest(safeNormalize(offset * glm::inverse(glm::angleAxis(twist, axis))));
  const glm::vec3 v(swing.x, swing.y, swing.z);
  const float swingAngle = 2 * std::atan2(glm::length(v), swing.w);
  const bool twistInside = l.kind == LimitKind::Hinge ? twist >= l.minAngle && twist <= l.maxAngle
                                                      : twist >= l.minTwist && twist <= l.maxTwist;
  // Nothing to clamp: the very same quaternion back, so that a node left alone stays bit for bit
  // what it was (a rest rotation keeps its node's exact file matrix, rig/pose.cpp).
  const float allowedSwing = l.kind == LimitKind::Hinge ? 1e-6f : l.swing;
  if (twistInside && swingAngle <= allowedSwing) return local;
  if (l.kind == LimitKind::Hinge) {
    // Projection onto the axis: the twist part alone, the swing dropped.
    return safeNormalize(rest * glm::angleAxis(clampAngle(twist, l.minAngle, l.maxAngle), axis));
  }
  glm::quat clampedSwing = swing;
  if (swingAngle > l.swing && glm::length(v) > 0) clampedSwing = glm::angleAxis(l.swing, glm::normalize(v));
  return safeNormalize(rest * clampedSwing * glm::angleAxis(clampAngle(twist, l.minTwist, l.maxTwist), axis));
}

bool withinLimit(const JointLimit& l, const glm::quat& rest, const glm::quat& local, float tolerance) {
  const glm::quat q = safeNormalize(local);
  return rotationAngle(glm::inverse(clampToLimit(l, rest, q)) * q) <= tolerance;
}

void JointLimits::set(int node, const JointLimit& limit) {
  if (limit.kind == LimitKind::None)
    byNode_.erase(node);
  else
    byNode_[node] = limit;
}

const JointLimit* JointLimits::find(int node) const {
  auto it = byNode_.find(node);
  return it == byNode_.end() ? nullptr : &it->second;
}

void JointLimits::clampPose(const Model& model, Pose& pose) const {
  for (const auto& [node, limit] : byNode_)
    if (node >= 0 && node < static_cast<int>(pose.local.size()) && node < static_cast<int>(model.nodes.size()))
      if (const glm::quat q = clampToLimit(limit, model.nodes[node].rest.rotation, pose.local[node].rotation);
          q != pose.local[node].rotation)
        setRotation(pose, node, q);
}

}  // namespace skin
