#pragma once
// Euler angles for the joint panel, in Blender's default "XYZ" order: the rotation turns about
// x first, then y, then z (R = Rz * Ry * Rx), in degrees. Quaternions stay the truth; Euler
// angles are only how a person reads and types a rotation.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skin {

glm::vec3 eulerXyzDegrees(const glm::quat& q);
glm::quat quatFromEulerXyzDegrees(const glm::vec3& degrees);

}  // namespace skin
