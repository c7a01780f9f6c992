#include "core/rig/ik.h"

#include <cmath>
#include <vector>

namespace skin {

IkResult solveCcd(const Model& model, Pose& pose, int effector, const glm::vec3& target, const IkOptions& opt) {
  IkResult r;
  std::vector<int> chain;  // effector's ancestors, nearest first
  for (int p = model.nodes[effector].parent; p >= 0 && static_cast<int>(chain.size()) < opt.chainLength;
       p = model.nodes[p].parent)
    chain.push_back(p);
  r.chainUsed = static_cast<int>(chain.size());
  std::vector<glm::mat4> world = worldTransforms(model, pose);
  auto effectorPos = [&] { return glm::vec3(world[effector][3]); };
  r.distance = glm::length(effectorPos() - target);
  for (int it = 0; it < opt.iterations && r.distance > opt.tolerance && !chain.empty(); ++it) {
    r.iterations = it + 1;
    for (int joint : chain) {
      const glm::vec3 pivot(world[joint][3]);
      glm::vec3 toEffector = effectorPos() - pivot, toTarget = target - pivot;
      const float le = glm::length(toEffector), lt = glm::length(toTarget);
      if (le < 1e-8f || lt < 1e-8f) continue;
      toEffector /= le;
      toTarget /= lt;
      const float c = glm::clamp(glm::dot(toEffector, toTarget), -1.0f, 1.0f);
      glm::vec3 axis = glm::cross(toEffector, toTarget);
      const float s = glm::length(axis);
      if (s < 1e-7f) continue;  // already aligned (or exactly opposite: no preferred axis)
      const glm::quat worldDelta = glm::angleAxis(std::atan2(s, c), axis / s);
      // local' = inverse(parentWorldRotation) * delta * parentWorldRotation * local, with the
      // rotation parts taken from the (possibly scaled) world matrices.
      const int parent = model.nodes[joint].parent;
      glm::quat parentRot(1, 0, 0, 0);
      if (parent >= 0) parentRot = decompose(world[parent]).rotation;
      setRotation(pose, joint, glm::inverse(parentRot) * worldDelta * parentRot * pose.local[joint].rotation);
      updateSubtree(model, pose, joint, world);
    }
    r.distance = glm::length(effectorPos() - target);
  }
  return r;
}

}  // namespace skin
