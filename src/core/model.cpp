#include "core/model.h"

#include <algorithm>

namespace skin {

std::vector<uint32_t> Primitive::triangles() const {
  std::vector<uint32_t> idx = indices;
  if (idx.empty()) {
    idx.resize(positions.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<uint32_t>(i);
  }
  std::vector<uint32_t> tris;
  switch (mode) {
    case PrimitiveMode::Triangles:
      tris.assign(idx.begin(), idx.begin() + (idx.size() / 3) * 3);
      break;
    case PrimitiveMode::TriangleStrip:
      for (size_t i = 2; i < idx.size(); ++i) {
        // Every other triangle of a strip is flipped to keep the winding.
        if (i % 2 == 0) tris.insert(tris.end(), {idx[i - 2], idx[i - 1], idx[i]});
        else tris.insert(tris.end(), {idx[i - 1], idx[i - 2], idx[i]});
      }
      break;
    case PrimitiveMode::TriangleFan:
      for (size_t i = 2; i < idx.size(); ++i) tris.insert(tris.end(), {idx[0], idx[i - 1], idx[i]});
      break;
    default: break;
  }
  return tris;
}

size_t Primitive::triangleCount() const {
  size_t n = indices.empty() ? positions.size() : indices.size();
  switch (mode) {
    case PrimitiveMode::Triangles: return n / 3;
    case PrimitiveMode::TriangleStrip:
    case PrimitiveMode::TriangleFan: return n >= 3 ? n - 2 : 0;
    default: return 0;
  }
}

int skinSlotOf(const Skin& skin, int node) {
  const auto it = std::find(skin.joints.begin(), skin.joints.end(), node);
  return it == skin.joints.end() ? -1 : static_cast<int>(it - skin.joints.begin());
}

std::vector<int> Model::sceneNodes() const {
  std::vector<int> out;
  if (defaultScene < 0 || defaultScene >= static_cast<int>(scenes.size())) return out;
  std::vector<char> seen(nodes.size(), 0);
  std::vector<int> stack(scenes[defaultScene].roots.begin(), scenes[defaultScene].roots.end());
  while (!stack.empty()) {
    int n = stack.back();
    stack.pop_back();
    if (seen[n]) continue;
    seen[n] = 1;
    out.push_back(n);
    for (int c : nodes[n].children) stack.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace skin
