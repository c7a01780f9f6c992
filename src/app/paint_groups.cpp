#include "app/paint_groups.h"

#include <algorithm>

namespace skin::app {

std::vector<PaintGroup> paintGroups(const Model& model, const std::vector<SkinnedDraw>& draws) {
  std::vector<PaintGroup> out;
  for (size_t d = 0; d < draws.size(); ++d) {
    const int node = draws[d].node;
    auto it = std::find_if(out.begin(), out.end(), [&](const PaintGroup& g) { return g.node == node; });
    if (it == out.end()) {
      out.push_back({node, {}, {}});
      it = out.end() - 1;
    }
    it->draws.push_back(d);
    it->keys.push_back({model.nodes[node].mesh, draws[d].primitive});
  }
  return out;
}

paint::Parts partsOf(const Model& model, const PaintGroup& group) {
  if (group.keys.size() == 1) return paint::Parts(model.meshes[group.keys[0].first].primitives[group.keys[0].second]);
  std::vector<const Primitive*> prims;
  for (const auto& [mesh, primitive] : group.keys) prims.push_back(&model.meshes[mesh].primitives[primitive]);
  return paint::Parts(prims);
}

int partOf(const PaintGroup& group, size_t draw) {
  auto it = std::find(group.draws.begin(), group.draws.end(), draw);
  return it == group.draws.end() ? -1 : static_cast<int>(it - group.draws.begin());
}

std::vector<uint32_t> joinTriangles(const PaintGroup& group, const std::vector<std::vector<uint32_t>>& perDraw,
                                    const paint::Parts& parts) {
  if (group.draws.size() == 1) return perDraw[group.draws[0]];
  std::vector<uint32_t> out;
  for (size_t i = 0; i < group.draws.size(); ++i)
    for (uint32_t t : perDraw[group.draws[i]]) out.push_back(parts.first(i) + t);
  return out;
}

}  // namespace skin::app
