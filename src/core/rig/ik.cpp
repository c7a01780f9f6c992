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
  auto limitOf = [&](int joint) { return opt.limits ? opt.limits->find(joint) : nullptr; };
  auto parentRotation = [&](int joint) {
    const int parent = model.nodes[joint].parent;
    return parent >= 0 ? decompose(world[parent]).rotation : glm::quat(1, 0, 0, 0);
  };
  // A chain that starts outside its limits is brought inside, so that the result always is.
  if (opt.limits) {
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)  // the topmost first: one subtree update each
      if (const JointLimit* l = limitOf(*it)) {
        const glm::quat& local = pose.local[*it].rotation;
        if (const glm::quat q = clampToLimit(*l, model.nodes[*it].rest.rotation, local); q != local) {
          setRotation(pose, *it, q);
          updateSubtree(model, pose, *it, world);
        }
      }
  }
  r.distance = glm::length(effectorPos() - target);
  for (int it = 0; it < opt.iterations && r.distance > opt.tolerance && !chain.empty(); ++it) {
    r.iterations = it + 1;
    for (int joint : chain) {
      const glm::vec3 pivot(world[joint][3]);
      glm::vec3 toEffector = effectorPos() - pivot, toTarget = target - pivot;
      const JointLimit* limit = limitOf(joint);
      if (limit && limit->kind == LimitKind::Hinge) {
        // The hinge's world axis: it turns with rest * offset, and the offset's hinge part keeps it.
        const glm::vec3 hinge =
            glm::normalize(parentRotation(joint) * model.nodes[joint].rest.rotation * limit->axis);
        toEffector -= glm::dot(toEffector, hinge) * hinge;
        toTarget -= glm::dot(toTarget, hinge) * hinge;
      }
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
      const glm::quat parentRot = parentRotation(joint);
      const glm::quat next = glm::inverse(parentRot) * worldDelta * parentRot * pose.local[joint].rotation;
      setRotation(pose, joint, limit ? clampToLimit(*limit, model.nodes[joint].rest.rotation, next) : next);
      updateSubtree(model, pose, joint, world);
    }
    r.distance = glm::length(effectorPos() - target);
  }
  return r;
}

}  // namespace skin
