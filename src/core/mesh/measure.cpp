#include "core/mesh/measure.h"

#include <map>
#include <tuple>
#include <utility>

namespace skin {

double enclosedVolume(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& t) {
  double v = 0;
  for (size_t i = 0; i + 2 < t.size(); i += 3) {
    glm::dvec3 a(p[t[i]]), b(p[t[i + 1]]), c(p[t[i + 2]]);
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

double crossSectionArea(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& t, const glm::vec3& point,
                        const glm::vec3& normal) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(normal));
  const glm::dvec3 o(point);
  double twiceArea = 0;
  for (size_t i = 0; i + 2 < t.size(); i += 3) {
    glm::dvec3 v[3] = {glm::dvec3(p[t[i]]), glm::dvec3(p[t[i + 1]]), glm::dvec3(p[t[i + 2]])};
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = glm::dot(v[k] - o, n);
    glm::dvec3 hits[2];
    int h = 0;
    for (int k = 0; k < 3 && h < 2; ++k) {
      int l = (k + 1) % 3;
      if ((d[k] < 0) != (d[l] < 0)) hits[h++] = v[k] + (v[l] - v[k]) * (d[k] / (d[k] - d[l]));
    }
    if (h != 2) continue;
    // Orient the segment along n x triangleNormal: counter-clockwise about n for outward faces.
    glm::dvec3 tn = glm::cross(v[1] - v[0], v[2] - v[0]);
    glm::dvec3 dir = glm::cross(n, tn);
    if (glm::dot(hits[1] - hits[0], dir) < 0) std::swap(hits[0], hits[1]);
    twiceArea += glm::dot(glm::cross(hits[0] - o, hits[1] - o), n);
  }
  return 0.5 * twiceArea;
}

bool isClosedManifold(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& t) {
  // Weld by exact position: seams duplicate vertices for normals or UVs.
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> weld(p.size());
  for (size_t i = 0; i < p.size(); ++i)
    weld[i] = ids.emplace(std::make_tuple(p[i].x, p[i].y, p[i].z), static_cast<uint32_t>(ids.size())).first->second;
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t i = 0; i + 2 < t.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = weld[t[i + k]], b = weld[t[i + (k + 1) % 3]];
      if (a == b) continue;  // degenerate after welding
      ++edges[{a, b}];
    }
  for (const auto& [e, count] : edges) {
    if (count != 1) return false;
    auto it = edges.find({e.second, e.first});
    if (it == edges.end() || it->second != 1) return false;
  }
  return !edges.empty();
}

}  // namespace skin
