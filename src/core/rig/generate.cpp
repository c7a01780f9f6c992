#include "core/rig/generate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/rig/pose.h"

namespace skin {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A capped tube along `axis` (0 = x, 1 = y) from 0 to length; caps have their own vertices so
// that they shade flat. `weightsAt(s)` gives the influences for a point at axial coordinate s.
template <class WeightsAt>
Primitive tube(int axis, float length, float radius, int rings, int segments, int influences, WeightsAt weightsAt) {
  Primitive p;
  p.influences = influences;
  auto place = [&](float s, float c0, float c1) {
    return axis == 0 ? glm::vec3(s, c0, c1) : glm::vec3(c1, s, c0);
  };
  auto addVertex = [&](const glm::vec3& pos, const glm::vec3& n, float s, const glm::vec2& uv) {
    p.positions.push_back(pos);
    p.normals.push_back(n);
    p.texcoords.push_back(uv);
    std::vector<std::pair<uint16_t, float>> w = weightsAt(s);
    for (int k = 0; k < influences; ++k) {
      p.joints.push_back(k < static_cast<int>(w.size()) ? w[k].first : 0);
      p.weights.push_back(k < static_cast<int>(w.size()) ? w[k].second : 0.0f);
    }
  };
  for (int r = 0; r <= rings; ++r) {
    float s = length * r / rings;
    for (int k = 0; k < segments; ++k) {
      float a = 2 * kPi * k / segments;
      float c0 = std::cos(a), c1 = std::sin(a);
      addVertex(place(s, radius * c0, radius * c1), place(0, c0, c1), s, glm::vec2(float(k) / segments, float(r) / rings));
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      uint32_t a = r * segments + k, b = r * segments + (k + 1) % segments;
      uint32_t c = a + segments, d = b + segments;
      // Counter-clockwise seen from outside.
      p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
    }
  for (int end = 0; end < 2; ++end) {
    float s = end ? length : 0.0f;
    glm::vec3 n = place(end ? 1.0f : -1.0f, 0, 0);
    uint32_t center = static_cast<uint32_t>(p.positions.size());
    addVertex(place(s, 0, 0), n, s, glm::vec2(0.5f));
    uint32_t first = static_cast<uint32_t>(p.positions.size());
    for (int k = 0; k < segments; ++k) {
      float a = 2 * kPi * k / segments;
      addVertex(place(s, radius * std::cos(a), radius * std::sin(a)), n, s, glm::vec2(0.5f));
    }
    for (int k = 0; k < segments; ++k) {
      uint32_t a = first + k, b = first + (k + 1) % segments;
      if (end) p.indices.insert(p.indices.end(), {center, a, b});
      else p.indices.insert(p.indices.end(), {center, b, a});
    }
  }
  return p;
}

// Rotation keys about `axis` from 0 to `degrees`, every 30 degrees (so LINEAR slerp between
// neighbours never has to choose between two arcs).
AnimSampler rotationRamp(const glm::vec3& axis, float degrees, float duration) {
  AnimSampler s;
  s.width = 4;
  s.interpolation = Interpolation::Linear;
  int steps = static_cast<int>(std::ceil(degrees / 30.0f));
  for (int i = 0; i <= steps; ++i) {
    float u = float(i) / steps;
    glm::quat q = glm::angleAxis(glm::radians(degrees * u), axis);
    s.times.push_back(duration * u);
    s.values.insert(s.values.end(), {q.x, q.y, q.z, q.w});
  }
  return s;
}

// The triangles for which `keep(centroid)` holds, as a primitive of their own: the vertices
// they use, renumbered in their order, with every attribute.
template <class Keep>
Primitive trianglesWhere(const Primitive& p, Keep keep) {
  Primitive out;
  out.influences = p.influences;
  std::vector<uint32_t> renumbered(p.vertexCount(), UINT32_MAX);
  auto use = [&](uint32_t v) {
    if (renumbered[v] == UINT32_MAX) {
      renumbered[v] = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(p.positions[v]);
      out.normals.push_back(p.normals[v]);
      out.texcoords.push_back(p.texcoords[v]);
      for (int k = 0; k < p.influences; ++k) {
        out.joints.push_back(p.joints[v * p.influences + k]);
        out.weights.push_back(p.weights[v * p.influences + k]);
      }
    }
    return renumbered[v];
  };
  for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
    const glm::vec3 c = (p.positions[p.indices[i]] + p.positions[p.indices[i + 1]] + p.positions[p.indices[i + 2]]) / 3.0f;
    if (!keep(c)) continue;
    for (int k = 0; k < 3; ++k) out.indices.push_back(use(p.indices[i + k]));
  }
  return out;
}

Material plainMaterial(const char* name, glm::vec4 color) {
  Material m;
  m.name = name;
  m.baseColorFactor = color;
  return m;
}

}  // namespace

Model makeCandyWrapperRig() {
  using S = CandyWrapperShape;
  Model m;
  m.path = "candy_wrapper.glb";
  Node base, tip, mesh;
  base.name = "Base";
  base.children = {1};
  tip.name = "Tip";
  tip.parent = 0;
  tip.rest.translation = glm::vec3(S::kJointX, 0, 0);
  mesh.name = "Cylinder";
  mesh.mesh = 0;
  mesh.skin = 0;
  m.nodes = {base, tip, mesh};
  for (auto& n : m.nodes) n.restMatrix = toMatrix(n.rest);
  m.nodeOrder = {0, 1, 2};
  auto weights = [](float x) {
    float u = std::clamp((x - (S::kJointX - S::kBlendHalfWidth)) / (2 * S::kBlendHalfWidth), 0.0f, 1.0f);
    float t = u * u * (3 - 2 * u);
    return std::vector<std::pair<uint16_t, float>>{{0, 1 - t}, {1, t}};
  };
  Mesh mesh0;
  mesh0.name = "Cylinder";
  mesh0.primitives.push_back(tube(0, S::kLength, S::kRadius, 64, 48, 4, weights));
  mesh0.primitives[0].material = 0;
  m.meshes = {mesh0};
  Skin skin;
  skin.name = "Chain";
  skin.joints = {0, 1};
  skin.skeleton = 0;
  skin.inverseBind = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(-S::kJointX, 0, 0))};
  skin.root = findRootJoint(m, skin);
  m.skins = {skin};
  Animation twist, bend;
  twist.name = "twist";
  twist.samplers = {rotationRamp(glm::vec3(1, 0, 0), 180.0f, S::kDuration)};
  twist.channels = {AnimChannel{1, AnimPath::Rotation, 0}};
  bend.name = "bend";
  bend.samplers = {rotationRamp(glm::vec3(0, 0, 1), 150.0f, S::kDuration)};
  bend.channels = {AnimChannel{1, AnimPath::Rotation, 0}};
  for (Animation* a : {&twist, &bend}) a->end = S::kDuration;
  m.animations = {twist, bend};
  m.materials = {plainMaterial("Candy", glm::vec4(0.85f, 0.35f, 0.3f, 1.0f))};
  m.scenes = {Scene{"Scene", {0, 2}}};
  m.defaultScene = 0;
  return m;
}

Model makeGlovedArmRig() {
  constexpr float kSeam = GlovedArmShape::kSeamX;
  Model m = makeCandyWrapperRig();
  m.path = "gloved_arm.glb";
  m.nodes[2].name = "Arm";
  m.meshes[0].name = "Arm";
  const Primitive whole = m.meshes[0].primitives[0];
  Primitive sleeve = trianglesWhere(whole, [&](const glm::vec3& c) { return c.x < kSeam; });
  Primitive glove = trianglesWhere(whole, [&](const glm::vec3& c) { return c.x >= kSeam; });
  sleeve.material = 0;
  glove.material = 1;
  m.meshes[0].primitives = {sleeve, glove};
  m.materials = {plainMaterial("Sleeve", glm::vec4(0.3f, 0.45f, 0.8f, 1.0f)), plainMaterial("Glove", glm::vec4(0.9f, 0.75f, 0.3f, 1.0f))};
  return m;
}

Model makeUnboundCandyWrapperRig() {
  using S = CandyWrapperShape;
  Model m = makeCandyWrapperRig();
  m.path = "unbound_candy_wrapper.glb";
  m.animations.resize(1);  // twist is enough to see it deform
  Node& node = m.nodes[2];
  node.skin = -1;
  node.rest.translation = glm::vec3(0.7f, 0.2f, -0.1f);
  node.rest.rotation = glm::normalize(glm::angleAxis(glm::radians(35.0f), glm::normalize(glm::vec3(1, 2, 3))));
  node.rest.scale = glm::vec3(0.5f, 2.0f, 1.25f);
  node.restMatrix = toMatrix(node.rest);
  const glm::mat4 meshFromWorld = glm::inverse(node.restMatrix);
  const glm::mat3 normalFromWorld = glm::transpose(glm::mat3(node.restMatrix));  // inverse transpose of the inverse
  Primitive p = tube(0, S::kLength, S::kRadius, 24, 16, 0, [](float) { return std::vector<std::pair<uint16_t, float>>{}; });
  p.material = 0;
  MorphTarget bulge;
  for (const auto& q : p.positions) {
    const float u = std::clamp(1.0f - std::abs(q.x - S::kJointX) / 0.5f, 0.0f, 1.0f);
    bulge.positions.push_back(glm::vec3(0, q.y, q.z) * (0.6f * u));
  }
  for (size_t v = 0; v < p.positions.size(); ++v) {
    p.positions[v] = glm::vec3(meshFromWorld * glm::vec4(p.positions[v], 1.0f));
    p.normals[v] = glm::normalize(normalFromWorld * p.normals[v]);
    bulge.positions[v] = glm::mat3(meshFromWorld) * bulge.positions[v];
  }
  p.targets = {bulge};
  m.meshes[0].primitives = {p};
  m.meshes[0].defaultWeights = {0.5f};
  node.morphWeights = {0.5f};
  return m;
}

Model makeEightInfluenceRig() {
  constexpr int kJoints = 8;
  constexpr float kSpacing = 0.5f, kLength = kJoints * kSpacing;
  Model m;
  m.path = "eight_influences.glb";
  for (int j = 0; j < kJoints; ++j) {
    Node n;
    n.name = "Bone" + std::to_string(j);
    n.parent = j - 1;
    if (j + 1 < kJoints) n.children = {j + 1};
    n.rest.translation = glm::vec3(0, j == 0 ? 0.0f : kSpacing, 0);
    n.restMatrix = toMatrix(n.rest);
    m.nodes.push_back(n);
  }
  Node meshNode;
  meshNode.name = "Tube";
  meshNode.mesh = 0;
  meshNode.skin = 0;
  m.nodes.push_back(meshNode);
  for (int i = 0; i <= kJoints; ++i) m.nodeOrder.push_back(i);
  // Gaussian falloff around each joint's segment middle; all 8 stay non-zero everywhere.
  auto weights = [&](float y) {
    std::vector<std::pair<uint16_t, float>> w;
    float sum = 0;
    for (int j = 0; j < kJoints; ++j) {
      float c = (j + 0.5f) * kSpacing;
      float v = std::exp(-0.5f * (y - c) * (y - c) / (0.45f * 0.45f)) + 1e-3f;
      w.push_back({static_cast<uint16_t>(j), v});
      sum += v;
    }
    for (auto& [j, v] : w) v /= sum;
    return w;
  };
  Mesh mesh;
  mesh.name = "Tube";
  mesh.primitives.push_back(tube(1, kLength, 0.3f, 64, 32, 8, weights));
  mesh.primitives[0].material = 0;
  m.meshes = {mesh};
  Skin skin;
  skin.name = "Chain";
  skin.skeleton = 0;
  for (int j = 0; j < kJoints; ++j) {
    skin.joints.push_back(j);
    skin.inverseBind.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(0, -j * kSpacing, 0)));
  }
  skin.root = findRootJoint(m, skin);
  m.skins = {skin};
  Animation wave;
  wave.name = "wave";
  const float duration = 2.0f;
  for (int j = 1; j < kJoints; ++j) {
    AnimSampler s;
    s.width = 4;
    for (int k = 0; k <= 16; ++k) {
      float t = duration * k / 16;
      float angle = glm::radians(25.0f) * std::sin(2 * kPi * (t / duration) - 0.6f * j);
      glm::quat q = glm::angleAxis(angle, glm::vec3(0, 0, 1));
      s.times.push_back(t);
      s.values.insert(s.values.end(), {q.x, q.y, q.z, q.w});
    }
    wave.samplers.push_back(s);
    wave.channels.push_back(AnimChannel{j, AnimPath::Rotation, j - 1});
  }
  wave.end = duration;
  m.animations = {wave};
  m.materials = {plainMaterial("Tube", glm::vec4(0.3f, 0.55f, 0.85f, 1.0f))};
  m.scenes = {Scene{"Scene", {0, kJoints}}};
  m.defaultScene = 0;
  return m;
}

}  // namespace skin
