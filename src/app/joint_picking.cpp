#include "app/joint_picking.h"

namespace skin::app {

std::vector<ScreenJoint> projectJoints(const std::vector<int>& nodes, const std::vector<glm::vec3>& world,
                                       const glm::mat4& viewProj, glm::vec2 viewport) {
  std::vector<ScreenJoint> out;
  out.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    ScreenJoint j;
    j.node = nodes[i];
    glm::vec4 clip = viewProj * glm::vec4(world[i], 1.0f);
    j.visible = clip.w > 1e-6f;
    if (j.visible) {
      glm::vec3 ndc = glm::vec3(clip) / clip.w;
      j.pixel = {(ndc.x * 0.5f + 0.5f) * viewport.x, (0.5f - 0.5f * ndc.y) * viewport.y};
      j.depth = ndc.z;
      j.visible = ndc.z >= -1.0f && ndc.z <= 1.0f;
    }
    out.push_back(j);
  }
  return out;
}

int pickJoint(const std::vector<ScreenJoint>& joints, glm::vec2 cursor, float radius) {
  int best = -1;
  float bestDistance = radius, bestDepth = 2.0f;
  for (const auto& j : joints) {
    if (!j.visible) continue;
    const float d = glm::length(j.pixel - cursor);
    if (d > radius) continue;
    // Two pixels apart count as a tie: then the nearer joint wins (a hand in front of a hip).
    if (best < 0 || d < bestDistance - 2.0f || (std::abs(d - bestDistance) <= 2.0f && j.depth < bestDepth)) {
      best = j.node;
      bestDistance = d;
      bestDepth = j.depth;
    }
  }
  return best;
}

}  // namespace skin::app
