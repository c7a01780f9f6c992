#include "core/paint/mirror.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace skin::paint {
namespace {

// Pairs of side markers, tried as whole words at the start or end of the name, or anywhere
// for the spelled-out forms.
const std::pair<const char*, const char*> kSides[] = {
    {"Left", "Right"}, {"left", "right"}, {"LEFT", "RIGHT"},
};
const std::pair<const char*, const char*> kSuffixes[] = {
    {".L", ".R"}, {".l", ".r"}, {"_L", "_R"}, {"_l", "_r"}, {"-L", "-R"}, {"-l", "-r"}, {" L", " R"},
};

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

std::string mirroredName(const std::string& name) {
  for (auto [a, b] : kSuffixes) {
    const std::string sa = a, sb = b;
    if (endsWith(name, sa)) return name.substr(0, name.size() - sa.size()) + sb;
    if (endsWith(name, sb)) return name.substr(0, name.size() - sb.size()) + sa;
    // Prefixes: "L_arm", "r.hand".
    const std::string pa = sa.substr(1) + sa[0], pb = sb.substr(1) + sb[0];
    if (name.rfind(pa, 0) == 0 && name.size() > pa.size()) return pb + name.substr(pa.size());
    if (name.rfind(pb, 0) == 0 && name.size() > pb.size()) return pa + name.substr(pb.size());
  }
  for (auto [a, b] : kSides) {
    const std::string sa = a, sb = b;
    if (auto at = name.find(sa); at != std::string::npos) return name.substr(0, at) + sb + name.substr(at + sa.size());
    if (auto at = name.find(sb); at != std::string::npos) return name.substr(0, at) + sa + name.substr(at + sb.size());
  }
  return "";
}

std::vector<uint16_t> mirrorJoints(const Model& model, const Skin& skin) {
  std::map<std::string, uint16_t> byName;
  for (size_t j = 0; j < skin.joints.size(); ++j) byName[model.nodes[skin.joints[j]].name] = static_cast<uint16_t>(j);
  std::vector<uint16_t> out(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    out[j] = static_cast<uint16_t>(j);
    const std::string other = mirroredName(model.nodes[skin.joints[j]].name);
    if (auto it = byName.find(other); !other.empty() && it != byName.end()) out[j] = it->second;
  }
  return out;
}

std::vector<uint32_t> mirrorPoints(const Primitive& prim, const Topology& t, int axis, float tolerance) {
  std::vector<uint32_t> out(t.points(), kNoMirror);
  // Sorted by the mirrored coordinate, then a window search: O(n log n).
  std::vector<uint32_t> order(t.points());
  for (uint32_t p = 0; p < t.points(); ++p) order[p] = p;
  auto pos = [&](uint32_t p) { return prim.positions[t.members[p][0]]; };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return pos(a)[axis] < pos(b)[axis]; });
  std::vector<float> keys(order.size());
  for (size_t i = 0; i < order.size(); ++i) keys[i] = pos(order[i])[axis];
  for (uint32_t p = 0; p < t.points(); ++p) {
    glm::vec3 m = pos(p);
    m[axis] = -m[axis];
    auto lo = std::lower_bound(keys.begin(), keys.end(), m[axis] - tolerance);
    float best = tolerance;
    for (auto it = lo; it != keys.end() && *it <= m[axis] + tolerance; ++it) {
      const uint32_t q = order[it - keys.begin()];
      const float d = glm::length(pos(q) - m);
      if (d <= best) {
        best = d;
        out[p] = q;
      }
    }
  }
  return out;
}

}  // namespace skin::paint
