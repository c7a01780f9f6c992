#include "core/skinning/compare.h"

#include "core/mesh/bounds.h"
#include "core/mesh/measure.h"

namespace skin {
namespace {

const Primitive& primitiveOf(const Model& model, const SkinnedDraw& d) {
  return model.meshes[model.nodes[d.node].mesh].primitives[d.primitive];
}

}  // namespace

MethodComparer::MethodComparer(const Model& model, const std::vector<SkinnedDraw>& draws) {
  const Pose rest = restPose(model);
  const auto atRest = deformDraws(model, draws, rest, {Method::Lbs, Kernel::Fast, 0});
  modelSize_ = posedBounds(model, rest, Method::Lbs).diagonal();
  allClosed_ = !draws.empty();
  for (size_t i = 0; i < draws.size(); ++i) {
    const Primitive& prim = primitiveOf(model, draws[i]);
    const auto tris = prim.triangles();
    const bool closed = isClosedManifold(prim.positions, tris);
    closed_.push_back(closed ? 1 : 0);
    triangles_.push_back(closed ? tris : std::vector<uint32_t>{});
    if (!closed) {
      allClosed_ = false;
      continue;
    }
    restVolume_ += enclosedVolume(atRest[i].positions, tris);
  }
}

MethodComparison MethodComparer::compare(const Model& model, const std::vector<SkinnedDraw>& draws,
                                         const Pose& pose) const {
  MethodComparison c;
  const auto lbs = deformDraws(model, draws, pose, {Method::Lbs, Kernel::Fast, 0});
  const auto dqs = deformDraws(model, draws, pose, {Method::Dqs, Kernel::Fast, 0});
  c.modelSize = modelSize_;
  c.closed = allClosed_;
  c.restVolume = restVolume_;
  for (size_t i = 0; i < draws.size(); ++i) {
    std::vector<float> d(lbs[i].positions.size());
    for (size_t v = 0; v < d.size(); ++v) {
      d[v] = glm::length(lbs[i].positions[v] - dqs[i].positions[v]);
      c.largest = std::max(c.largest, d[v]);
    }
    c.distance.push_back(std::move(d));
    if (!closed_[i]) continue;
    c.lbsVolume += enclosedVolume(lbs[i].positions, triangles_[i]);
    c.dqsVolume += enclosedVolume(dqs[i].positions, triangles_[i]);
  }
  return c;
}

MethodComparison compareMethods(const Model& model, const std::vector<SkinnedDraw>& draws, const Pose& pose) {
  return MethodComparer(model, draws).compare(model, draws, pose);
}

}  // namespace skin
