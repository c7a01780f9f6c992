#pragma once
// Joint limits for inverse kinematics: how far a joint may turn away from its rest local rotation.
//
// A limit is measured on the joint's offset from rest, `offset = inverse(rest) * local` (so that
// local = rest * offset): the rotation the joint makes in its own rest frame. Limits are therefore
// independent of how the rig orients its bones (Blender's +Y bones, Mixamo's, a VRM's identity
// rests): an axis is a direction in the joint's rest frame, a rest pose is always offset 0.
//
//   Hinge  one degree of freedom (elbow, knee): the offset is projected onto the hinge axis (its
//          twist about that axis, see below), which drops any sideways part, and the angle is
//          clamped to [minAngle, maxAngle].
//   Cone   a ball joint (shoulder, hip, wrist): the offset is split into a swing, which moves the
//          bone's direction (`axis`, the twist axis) within a cone of half-angle `swing`, and a
//          twist about the bone, clamped to [minTwist, maxTwist].
//
// Why swing-twist and not Euler angles: the two things a ball joint limits are where the bone
// points and how far it rolls about itself; swing-twist gives exactly those two numbers for every
// rotation, without the order dependence and the gimbal singularities of three Euler angles.
#include <map>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model.h"
#include "core/rig/pose.h"

namespace skin {

enum class LimitKind { None, Hinge, Cone };

struct JointLimit {
  LimitKind kind = LimitKind::None;
  // Hinge: the rotation axis; Cone: the twist axis (the bone's direction). Unit, in the joint's
  // rest frame (the frame `offset` turns in).
  glm::vec3 axis{1, 0, 0};
  float minAngle = 0, maxAngle = 0;  // Hinge: radians about `axis`, min <= 0 <= max for the rest to be allowed
  float swing = 0;                   // Cone: half-angle of the swing cone, radians in [0, pi]
  float minTwist = 0, maxTwist = 0;  // Cone: radians about `axis`

  static JointLimit hinge(const glm::vec3& axis, float minAngle, float maxAngle);
  static JointLimit cone(const glm::vec3& twistAxis, float swing, float minTwist, float maxTwist);
};

// Why a limit cannot be used (an axis that is zero or not finite, min > max, angles outside
// [-pi, pi], a swing outside [0, pi]), or nothing when it can. None is always valid.
std::optional<std::string> invalidLimit(const JointLimit& limit);

// The rotation about unit `axis` contained in `q` (the twist of a swing-twist split q = swing *
// twist, swing's axis perpendicular to `axis`), as a signed angle in [-pi, pi]. 0 when q is a
// half turn about an axis perpendicular to `axis` (no twist is defined there).
float twistAngle(const glm::quat& q, const glm::vec3& axis);

// The local rotation nearest `local` that `limit` allows, for a joint whose rest local rotation is
// `rest`. Pure; an offset inside the limit comes back unchanged (up to float rounding and the
// quaternion's sign). Angles outside a range go to the nearer end, measured around the circle.
glm::quat clampToLimit(const JointLimit& limit, const glm::quat& rest, const glm::quat& local);

// Whether `local` is within `limit` (it differs from its clamped rotation by at most `tolerance`
// radians).
bool withinLimit(const JointLimit& limit, const glm::quat& rest, const glm::quat& local, float tolerance = 1e-4f);

// Limits by node index; a node without an entry is free.
class JointLimits {
 public:
  // Sets the limit of `node`; a None limit removes the entry.
  void set(int node, const JointLimit& limit);
  void erase(int node) { byNode_.erase(node); }
  // The limit of `node`, or nullptr when it is free.
  const JointLimit* find(int node) const;
  bool empty() const { return byNode_.empty(); }
  size_t size() const { return byNode_.size(); }
  const std::map<int, JointLimit>& entries() const { return byNode_; }

  // Clamps every limited node of `pose` in place (rest rotations are the model's); nodes inside
  // their limits keep their rotations bit for bit.
  void clampPose(const Model& model, Pose& pose) const;

 private:
  std::map<int, JointLimit> byNode_;
};

}  // namespace skin
