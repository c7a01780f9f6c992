#include "core/math/euler.h"

#include <cmath>

namespace skin {

glm::vec3 eulerXyzDegrees(const glm::quat& q) {
  const glm::mat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
  // For R = Rz Ry Rx: row 2 is (-sin y, cos y sin x, cos y cos x), column 0 is cos y (cos z, sin z).
  const float sy = glm::clamp(-m[0][2], -1.0f, 1.0f);
  float x, y = std::asin(sy), z;
  if (std::abs(sy) < 0.99999f) {
    x = std::atan2(m[1][2], m[2][2]);
    z = std::atan2(m[0][1], m[0][0]);
  } else {
    // Gimbal lock: x and z turn about the same axis; put it all in z.
    x = 0.0f;
    z = std::atan2(-m[1][0], m[1][1]);
  }
  return glm::degrees(glm::vec3(x, y, z));
}

glm::quat quatFromEulerXyzDegrees(const glm::vec3& d) {
  const glm::vec3 r = glm::radians(d);
  return glm::normalize(glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
                        glm::angleAxis(r.x, glm::vec3(1, 0, 0)));
}

}  // namespace skin
