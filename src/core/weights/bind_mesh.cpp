#include "core/weights/bind_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/bounds.h"
#include "core/paint/influences.h"
#include "core/rig/pose.h"

namespace skin::weights {
namespace {

std::string prefix(const std::string& fileName) { return fileName.empty() ? "" : fileName + ": "; }

std::string nodeLabel(const Model& model, int node) {
  const std::string& name = model.nodes[node].name;
  return "nodes[" + std::to_string(node) + "]" + (name.empty() ? "" : " '" + name + "'");
}

const char* modeName(PrimitiveMode m) {
  switch (m) {
    case PrimitiveMode::Points: return "points";
    case PrimitiveMode::Lines:
    case PrimitiveMode::LineLoop:
    case PrimitiveMode::LineStrip: return "lines";
    default: return "triangles";
  }
}

// Deltas of a morph target go with their vertex: `linear` maps a delta, `scale` is the factor
// the vertex's own normal or tangent was normalised by (so base + weighted deltas keeps the
// direction the transformed sum has).
void transformDeltas(std::vector<glm::vec3>& deltas, size_t v, const glm::mat3& linear, float scale) {
  if (v < deltas.size()) deltas[v] = linear * deltas[v] * scale;
}

// Moves vertex v of `prim` by the affine `m`: positions by m, normals by its inverse
// transpose (or, undoing LBS, which turns normals by the blended matrix itself as three.js
// does, by the linear part), tangents by its linear part, morph deltas alike.
void transformVertex(Primitive& prim, size_t v, const glm::mat4& m, bool normalsByLinearPart = false) {
  const glm::mat3 linear(m);
  const glm::mat3 normalMatrix = normalsByLinearPart ? linear : glm::transpose(glm::inverse(linear));
  const float handedness = glm::determinant(linear) < 0 ? -1.0f : 1.0f;
  prim.positions[v] = glm::vec3(m * glm::vec4(prim.positions[v], 1.0f));
  float ns = 1.0f, ts = 1.0f;
  if (v < prim.normals.size()) {
    const glm::vec3 n = normalMatrix * prim.normals[v];
    const float len = glm::length(n);
    ns = len > 0 ? 1.0f / len : 1.0f;
    prim.normals[v] = n * ns;
  }
  if (v < prim.tangents.size()) {
    const glm::vec3 t = linear * glm::vec3(prim.tangents[v]);
    const float len = glm::length(t);
    ts = len > 0 ? 1.0f / len : 1.0f;
    prim.tangents[v] = glm::vec4(t * ts, prim.tangents[v].w * handedness);
  }
  for (auto& target : prim.targets) {
    transformDeltas(target.positions, v, linear, 1.0f);
    transformDeltas(target.normals, v, normalMatrix, ns);
    transformDeltas(target.tangents, v, linear, ts);
  }
}

bool animated(const Model& model, int node) {
  for (const auto& a : model.animations)
    for (const auto& c : a.channels)
      if (c.node == node && c.path != AnimPath::Weights) return true;
  return false;
}

}  // namespace

int findNodeByKey(const Model& model, const std::string& key) {
  if (!key.empty() && std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    if (key.size() > 9) return -1;
    const int n = std::stoi(key);
    return n < static_cast<int>(model.nodes.size()) ? n : -1;
  }
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].name == key) return static_cast<int>(n);
  return -1;
}

Status checkBindable(const Model& model, int node, int skin, const std::string& fileName) {
  const std::string pre = prefix(fileName);
  if (node < 0 || node >= static_cast<int>(model.nodes.size()))
    return Error{pre + "nodes[" + std::to_string(node) + "]: no such node (the file has " +
                 std::to_string(model.nodes.size()) + ")"};
  const Node& n = model.nodes[node];
  const std::string where = pre + nodeLabel(model, node);
  if (n.mesh < 0 || n.mesh >= static_cast<int>(model.meshes.size())) return Error{where + " draws no mesh"};
  if (n.skin >= 0)
    return Error{where + " is already skinned (skin " + std::to_string(n.skin) +
                 "): use `skinlab autoweights` to compute its weights again"};
  if (model.skins.empty()) return Error{pre + "the file has no skin to bind " + nodeLabel(model, node) + " to"};
  if (skin < 0 || skin >= static_cast<int>(model.skins.size()))
    return Error{pre + "skins[" + std::to_string(skin) + "]: no such skin (the file has " +
                 std::to_string(model.skins.size()) + ")"};
  if (model.skins[skin].joints.empty()) return Error{pre + "skins[" + std::to_string(skin) + "] has no joints"};
  const Mesh& mesh = model.meshes[n.mesh];
  if (mesh.primitives.empty()) return Error{where + ": meshes[" + std::to_string(n.mesh) + "] has no primitives"};
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    const Primitive& prim = mesh.primitives[p];
    const std::string at = where + ": meshes[" + std::to_string(n.mesh) + "].primitives[" + std::to_string(p) + "]";
    if (prim.triangleCount() == 0)
      return Error{at + (modeName(prim.mode) == std::string("triangles") ? std::string(" has no triangles")
                                                                        : std::string(" draws ") + modeName(prim.mode)) +
                   ": only triangle meshes can be bound"};
  }
  return Ok{};
}

Result<MeshBinding> computeBinding(const Model& model, const BindRequest& request, const Progress& progress,
                                   const std::string& fileName) {
  if (Status st = checkBindable(model, request.node, request.skin, fileName); !st) return st.error();
  const AutoWeightsMethod* method = findAutoWeightsMethod(request.method);
  if (!method)
    return Error{prefix(fileName) + "'" + request.method + "' is not an automatic-weight method (" +
                 autoWeightsMethodIds(", ") + ")"};
  const std::string where = prefix(fileName) + nodeLabel(model, request.node);
  const Node& node = model.nodes[request.node];
  const Skin& skin = model.skins[request.skin];

  MeshBinding b;
  b.node = request.node;
  b.skin = request.skin;
  for (size_t k = 0; k < model.nodes.size() && !b.newMesh; ++k)
    b.newMesh = static_cast<int>(k) != request.node && model.nodes[k].mesh == node.mesh;
  b.mesh = b.newMesh ? static_cast<int>(model.meshes.size()) : node.mesh;
  b.bound = model.meshes[node.mesh];
  const int fileMesh = b.bound.copyOf >= 0 ? b.bound.copyOf : node.mesh;
  if (b.newMesh) {
    b.bound.copyOf = fileMesh;
    b.notes.push_back("meshes[" + std::to_string(node.mesh) +
                      "] is drawn by other nodes too: this node gets its own copy of it");
  }

  // 1. The node's world transform at rest into the vertices.
  const std::vector<glm::mat4> world = worldTransforms(model, restPose(model));
  const glm::mat4 worldFromMesh = world[request.node];
  const float det = glm::determinant(glm::mat3(worldFromMesh));
  if (!std::isfinite(det) || std::abs(det) < 1e-18f)
    return Error{where + ": its world transform is singular (a zero scale), so it cannot be baked"};
  for (Primitive& prim : b.bound.primitives) {
    for (size_t v = 0; v < prim.vertexCount(); ++v) transformVertex(prim, v, worldFromMesh);
    if (det < 0) {
      // A mirror turns the front faces around: reverse every triangle (a list, whatever it was).
      std::vector<uint32_t> tris = prim.triangles();
      for (size_t t = 0; t + 2 < tris.size(); t += 3) std::swap(tris[t + 1], tris[t + 2]);
      prim.indices = std::move(tris);
      prim.mode = PrimitiveMode::Triangles;
    }
    prim.geometryEdited = true;
  }
  if (det < 0) b.notes.push_back("the node's transform mirrors: the triangles' winding was reversed");

  // 2. Where the user saw the skeleton: its rest pose. The file's IBMs put the joints there
  // unless the skeleton was posed after binding; then the bones come from the rest pose.
  const std::vector<glm::mat4> joints = jointMatrices(model, request.skin, world);
  std::vector<glm::vec3> points;
  for (int j : skin.joints) points.push_back(glm::vec3(world[j][3]));
  for (const auto& prim : b.bound.primitives) points.insert(points.end(), prim.positions.begin(), prim.positions.end());
  const float size = std::max(boundsOf(points).diagonal(), 1e-6f);
  for (size_t j = 0; j < skin.joints.size() && !b.bindPoseDiffers; ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) {
        const float expected = c == r ? 1.0f : 0.0f;
        const float tolerance = c == 3 ? 1e-4f * size : 1e-4f;
        if (!(std::abs(joints[j][c][r] - expected) <= tolerance)) b.bindPoseDiffers = true;
      }
  Skin boneSkin = skin;
  if (b.bindPoseDiffers) {
    for (size_t j = 0; j < skin.joints.size(); ++j) boneSkin.inverseBind[j] = glm::inverse(world[skin.joints[j]]);
    b.notes.push_back("the skin's inverse bind matrices do not match its joints' rest pose: the weights come from the bones "
                      "at rest, and the vertices are placed so that the mesh is at rest where it was drawn");
  }
  const std::vector<Bone> bones = skinBones(model, boneSkin, request.bones);

  // 3. The weights, one primitive after another.
  std::vector<Envelope> envelopes;
  if (method->usesEnvelopes) {
    // Radii from the mesh being bound (the skin's other meshes may be a different part).
    std::vector<glm::vec3> all;
    for (const auto& prim : b.bound.primitives) all.insert(all.end(), prim.positions.begin(), prim.positions.end());
    envelopes = defaultEnvelopes(bones, all);
  }
  bool cancelled = false;
  const size_t count = b.bound.primitives.size();
  for (size_t p = 0; p < count && !cancelled; ++p) {
    Primitive& prim = b.bound.primitives[p];
    auto share = [&](float s) {
      if (progress && !progress((static_cast<float>(p) + std::clamp(s, 0.0f, 1.0f)) / static_cast<float>(count)))
        cancelled = true;
      return !cancelled;
    };
    WeightResult r = method->compute(prim, bones, envelopes, request.maxInfluences, share);
    if (cancelled) break;
    if (r.weights.size() != prim.vertexCount())
      return Error{where + ": " + method->id + " gave " + std::to_string(r.weights.size()) + " weights for " +
                   std::to_string(prim.vertexCount()) + " vertices of primitive " + std::to_string(p)};
    for (const auto& note : r.notes) b.notes.push_back("primitive " + std::to_string(p) + ": " + note);
    prim.influences = 4;
    prim.joints.assign(prim.vertexCount() * 4, 0);
    prim.weights.assign(prim.vertexCount() * 4, 0.0f);
    for (size_t v = 0; v < prim.vertexCount(); ++v) paint::write(prim, v, r.weights[v]);
    if (b.bindPoseDiffers) {
      // Each vertex at the inverse of its blended rest joint matrix: LBS at rest brings it back.
      for (size_t v = 0; v < prim.vertexCount(); ++v) {
        glm::mat4 blended(0.0f);
        float largest = -1;
        glm::mat4 dominant(1.0f);
        for (int s = 0; s < prim.influences; ++s) {
          const uint16_t j = prim.joints[v * prim.influences + s];
          const float w = prim.weights[v * prim.influences + s];
          if (!(w > 0)) continue;
          const glm::mat4& m = j == kFollowRoot ? joints.back() : joints[std::min<size_t>(j, joints.size() - 1)];
          blended += w * m;
          if (w > largest) largest = w, dominant = m;
        }
        if (largest < 0) blended = joints.back();
        // A blend of opposed rotations can be (nearly) singular: the strongest joint instead.
        if (!(std::abs(glm::determinant(glm::mat3(blended))) > 1e-6f)) blended = dominant;
        transformVertex(prim, v, glm::inverse(blended), true);
      }
    }
  }
  if (progress && !cancelled) progress(1.0f);
  if (cancelled) return Error{where + ": binding cancelled"};

  // 4. The node's own transform: ignored once skinned; the identity when nothing else needs it.
  b.resetTransform = node.children.empty() && !animated(model, request.node) &&
                     (node.rest != Trs{} || node.restMatrix != glm::mat4(1.0f));
  return b;
}

void applyBinding(Model& model, const MeshBinding& b) {
  Node& node = model.nodes[b.node];
  if (b.newMesh) {
    model.meshes.push_back(b.bound);
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
  } else {
    model.meshes[b.mesh] = b.bound;
    node.mesh = b.mesh;
  }
  node.skin = b.skin;
  if (b.resetTransform) {
    node.rest = Trs{};
    node.restMatrix = glm::mat4(1.0f);
    node.hadMatrix = false;
  }
}

Result<Model> bindMesh(const Model& model, const BindRequest& request, const Progress& progress,
                       const std::string& fileName) {
  auto binding = computeBinding(model, request, progress, fileName);
  if (!binding) return binding.error();
  Model out = model;
  applyBinding(out, *binding);
  return out;
}

}  // namespace skin::weights
