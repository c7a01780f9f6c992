#include "core/skinning/compare.h"

#include "core/mesh/bounds.h"
#include "core/mesh/measure.h"

namespace skin {

MethodComparison compareMethods(const Model& model, const std::vector<SkinnedDraw>& draws, const Pose& pose) {
  MethodComparison c;
  const auto lbs = deformDraws(model, draws, pose, {Method::Lbs, Kernel::Fast, 0});
  const auto dqs = deformDraws(model, draws, pose, {Method::Dqs, Kernel::Fast, 0});
  const Pose rest = restPose(model);
  const auto atRest = deformDraws(model, draws, rest, {Method::Lbs, Kernel::Fast, 0});
  c.modelSize = posedBounds(model, rest, Method::Lbs).diagonal();
  c.closed = !draws.empty();
  for (size_t i = 0; i < draws.size(); ++i) {
    const Primitive& prim = model.meshes[model.nodes[draws[i].node].mesh].primitives[draws[i].primitive];
    std::vector<float> d(lbs[i].positions.size());
    for (size_t v = 0; v < d.size(); ++v) {
      d[v] = glm::length(lbs[i].positions[v] - dqs[i].positions[v]);
      c.largest = std::max(c.largest, d[v]);
    }
    c.distance.push_back(std::move(d));
    const auto tris = prim.triangles();
    if (!isClosedManifold(prim.positions, tris)) {
      c.closed = false;
      continue;
    }
    c.restVolume += enclosedVolume(atRest[i].positions, tris);
    c.lbsVolume += enclosedVolume(lbs[i].positions, tris);
    c.dqsVolume += enclosedVolume(dqs[i].positions, tris);
  }
  return c;
}

}  // namespace skin
