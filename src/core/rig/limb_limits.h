#pragma once
// Joint limits read off a rig's rest pose: the hinge of an elbow or a knee, a generous cone for a
// shoulder, hip or wrist. No names here (core/motion/humanoid_limits.h finds the bones); only the
// geometry, so that the axis comes from the rig itself and not from a naming or axis convention
// (Blender's bones run along +Y, Mixamo's along their own axes, a VRM's rest rotations are identity).
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model.h"
#include "core/rig/joint_limits.h"

namespace skin {

enum class HingeAxisFrom {
  RestBend,  // the limb is bent at rest: the hinge is perpendicular to the plane of that bend
  Facing,    // the limb is straight at rest: the hinge is perpendicular to the limb and the way it flexes
};

struct LimbHinge {
  JointLimit limit;         // on the middle joint, axis in its rest frame
  glm::vec3 worldAxis{0};   // the same axis in the world at rest (unit)
  HingeAxisFrom from = HingeAxisFrom::Facing;
  float restFlexion = 0;    // radians the limb is already flexed at rest (negative: hyper-extended)
};

struct HingeRange {
  float maxFlexion;      // radians of flexion allowed from straight (elbow, knee: about 150 degrees)
  float hyperExtension;  // radians past straight the other way (a few degrees)
};

// The hinge of joint `middle` (elbow, knee) of a limb upper -> middle -> end (shoulder, elbow,
// wrist; hip, knee, ankle), given the rest world positions of its upper and end joints (joints
// between them, twist bones, do not matter; the end need not hang below the middle: an IK rig's
// foot), with `world` the rest pose's world transforms.
// A positive turn about the axis flexes the limb: it moves the end toward `flexToward` (a world
// direction: the character's front for an elbow, its back for a knee). A limb bent more than a few
// degrees at rest bends in its own plane, flexed or hyper-extended at rest as the lower bone leaves
// the upper bone's line toward `flexToward` or away from it (a rest pose may be an animation's
// frame: Lumberjack sits with a knee past 90 degrees); a straight one (or one bent sideways) in the
// plane of the limb and `flexToward`. The range is measured from the rest, so it is shifted by the
// rest's flexion (0 to maxFlexion from straight is -restFlexion to maxFlexion - restFlexion from the
// rest), and it always allows the rest itself.
// Nothing when the bones have no length or the limb points along `flexToward`.
std::optional<LimbHinge> inferLimbHinge(const Model& model, const std::vector<glm::mat4>& world, int middle,
                                        const glm::vec3& upper, const glm::vec3& end, const glm::vec3& flexToward,
                                        const HingeRange& range);

// A cone limit for the ball joint `joint` whose bone points along `boneDirection` (world, at rest:
// toward the next joint, or along the forearm for a wrist), allowing `swing` radians of swing from
// the rest direction and a twist within [-twist, twist]. Nothing when the direction has no length.
std::optional<JointLimit> inferConeLimit(const Model& model, const std::vector<glm::mat4>& world, int joint,
                                         const glm::vec3& boneDirection, float swing, float twist);

// The frame a joint's rest offset turns in (rig/joint_limits.h: local = rest * offset): world from
// that frame, the parent's world matrix times the rest rotation (linear part).
glm::mat3 worldFromRestFrame(const Model& model, const std::vector<glm::mat4>& world, int joint);

}  // namespace skin
