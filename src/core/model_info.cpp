#include "core/model_info.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/util/text.h"

namespace skin {

int maxInfluencesUsed(const Primitive& p) {
  int best = 0;
  for (size_t v = 0; v < p.vertexCount(); ++v) {
    int n = 0;
    for (int k = 0; k < p.influences; ++k) n += p.weights[v * p.influences + k] > 0.0f;
    best = std::max(best, n);
  }
  return best;
}

std::string describeModel(const Model& m, const Warnings& warnings) {
  constexpr size_t kListed = 6;  // long lists (BrainStem's 59 primitives, 84 skins) are cut here
  std::ostringstream o;
  o << fileNameOf(m.path) << "\n";
  o << "scenes: " << m.scenes.size();
  if (m.defaultScene >= 0) o << " (default " << m.defaultScene << (m.scenes[m.defaultScene].name.empty() ? "" : " '" + m.scenes[m.defaultScene].name + "'") << ")";
  o << "\n";
  size_t matrixNodes = 0;
  for (const auto& n : m.nodes) matrixNodes += n.hadMatrix;
  o << "nodes: " << m.nodes.size() << " (" << m.sceneNodes().size() << " in the default scene, " << matrixNodes
    << " with matrix)\n";
  size_t verts = 0, tris = 0;
  for (const auto& mesh : m.meshes)
    for (const auto& p : mesh.primitives) verts += p.vertexCount(), tris += p.triangleCount();
  o << "meshes: " << m.meshes.size() << ", " << verts << " vertices, " << tris << " triangles\n";
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    const Mesh& mesh = m.meshes[i];
    o << "  mesh " << i << (mesh.name.empty() ? "" : " '" + mesh.name + "'") << ": " << mesh.primitives.size()
      << " primitive" << (mesh.primitives.size() == 1 ? "" : "s") << "\n";
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      if (p == kListed && mesh.primitives.size() > kListed + 2) {
        o << "    ... " << mesh.primitives.size() - kListed << " more primitives\n";
        break;
      }
      const Primitive& pr = mesh.primitives[p];
      o << "    primitive " << p << ": " << pr.vertexCount() << " vertices, " << pr.triangleCount() << " triangles";
      if (pr.influences) {
        int used = maxInfluencesUsed(pr);
        o << ", " << pr.influences / 4 << " joint set" << (pr.influences > 4 ? "s" : "") << ", max " << used
          << " influence" << (used == 1 ? "" : "s");
      }
      if (!pr.targets.empty()) o << ", " << pr.targets.size() << " morph targets";
      if (pr.normals.empty()) o << ", no normals";
      o << "\n";
    }
  }
  o << "skins: " << m.skins.size() << "\n";
  for (size_t i = 0; i < m.skins.size(); ++i) {
    if (i == kListed && m.skins.size() > kListed + 2) {
      o << "  ... " << m.skins.size() - kListed << " more skins\n";
      break;
    }
    const Skin& s = m.skins[i];
    std::set<int> users;
    for (size_t n = 0; n < m.nodes.size(); ++n)
      if (m.nodes[n].skin == static_cast<int>(i)) users.insert(static_cast<int>(n));
    int maxInf = 0;
    for (int n : users)
      for (const auto& p : m.meshes[m.nodes[n].mesh].primitives) maxInf = std::max(maxInf, maxInfluencesUsed(p));
    const int rootNode = s.joints[s.root];
    const std::string rootName = m.nodes[rootNode].name.empty() ? "node " + std::to_string(rootNode)
                                                                : "'" + m.nodes[rootNode].name + "'";
    o << "  skin " << i << (s.name.empty() ? "" : " '" + s.name + "'") << ": " << s.joints.size() << " joints, root "
      << rootName << ", max " << maxInf << " influence" << (maxInf == 1 ? "" : "s") << " per vertex, used by "
      << users.size() << " node" << (users.size() == 1 ? "" : "s") << "\n";
  }
  o << "animations: " << m.animations.size() << "\n";
  for (size_t i = 0; i < m.animations.size(); ++i) {
    const Animation& a = m.animations[i];
    o << "  " << i << " '" << (a.name.empty() ? "<unnamed>" : a.name) << "': " << a.channels.size() << " channels, "
      << formatG9(a.duration()) << " s (" << formatG9(a.start) << " to " << formatG9(a.end) << ")\n";
  }
  if (m.avatar.isVrm()) {  // what retargeting reads; the not-simulated parts are among the warnings
    const Avatar& a = m.avatar;
    o << "avatar: " << vrmVersionName(a.version) << (a.title.empty() ? "" : " '" + a.title + "'")
      << (a.author.empty() ? "" : " by " + a.author) << (a.licence.empty() ? "" : ", licence " + a.licence) << ", "
      << a.humanBones.size() << " humanoid bones";
    if (a.springChains) o << ", " << a.springChains << " spring chains";
    if (a.constraints) o << ", " << a.constraints << " node constraints";
    o << "\n";
  }
  o << "warnings: " << warnings.items.size() << "\n";
  for (const auto& w : warnings.items) o << "  " << w << "\n";
  return o.str();
}

}  // namespace skin
