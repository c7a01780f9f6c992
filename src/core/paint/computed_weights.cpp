#include "core/paint/computed_weights.h"

#include <algorithm>

namespace skin::paint {

std::vector<VertexChange> computedWeightChanges(const Primitive& prim, const std::vector<Influences>& rows,
                                                const ComputedWeightsOptions& options) {
  std::vector<VertexChange> changes;
  if (rows.size() != prim.vertexCount()) return changes;
  const Rules& rules = options.rules;
  auto locked = [&](uint16_t joint) { return rules.locked.count(joint) > 0; };
  for (uint32_t v = 0; v < rows.size(); ++v) {
    VertexChange ch;
    ch.vertex = v;
    ch.before = read(prim, v);
    if (options.selectedOnly) {
      ch.after = ch.before;
      setWeight(ch.after, options.joint, weightOf(rows[v], options.joint), rules);
    } else if (rules.locked.empty()) {
      ch.after = rows[v];
    } else {
      // Locked joints keep their weights; the computed ones share what is left.
      Influences after;
      float kept = 0;
      for (const auto& in : ch.before)
        if (locked(in.joint)) {
          after.push_back(in);
          kept += in.weight;
        }
      float rest = 0;
      for (const auto& in : rows[v])
        if (!locked(in.joint)) rest += in.weight;
      for (const auto& in : rows[v])
        if (!locked(in.joint) && rest > 0) after.push_back({in.joint, in.weight * std::max(1.0f - kept, 0.0f) / rest});
      ch.after = after.empty() ? ch.before : after;
    }
    if (ch.after != ch.before) changes.push_back(std::move(ch));
  }
  return changes;
}

}  // namespace skin::paint
