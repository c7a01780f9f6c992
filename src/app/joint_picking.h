#pragma once
// Selecting a joint by clicking near it in the viewport: the joint whose screen position is
// closest to the cursor within a radius; among joints about as close, the one nearest the eye.
#include <vector>

#include <glm/glm.hpp>

namespace skin::app {

struct ScreenJoint {
  int node = -1;
  glm::vec2 pixel{0};  // window pixels, y down
  float depth = 0;     // NDC depth, smaller is nearer
  bool visible = false;
};

// Projects world positions (one per node in `nodes`) to the viewport.
std::vector<ScreenJoint> projectJoints(const std::vector<int>& nodes, const std::vector<glm::vec3>& world,
                                       const glm::mat4& viewProj, glm::vec2 viewport);

// The picked node, or -1 when no joint lies within `radius` pixels of `cursor`.
int pickJoint(const std::vector<ScreenJoint>& joints, glm::vec2 cursor, float radius = 10.0f);

}  // namespace skin::app
