#include "core/skinning/redeform.h"

#include <cmath>

namespace skin {
namespace {

// One vertex's morphed attributes, added in the order applyMorphTargets adds them, so the
// result rounds as the whole-primitive pass does.
void morphVertex(const Primitive& prim, const std::vector<float>& weights, uint32_t v, glm::vec3& p, glm::vec3* n,
                 glm::vec4* t) {
  for (size_t k = 0; k < prim.targets.size() && k < weights.size(); ++k) {
    const float w = weights[k];
    if (w == 0.0f) continue;
    const MorphTarget& mt = prim.targets[k];
    if (v < mt.positions.size()) p += w * mt.positions[v];
    if (n && v < mt.normals.size()) *n += w * mt.normals[v];
    if (t && v < mt.tangents.size()) *t += glm::vec4(w * mt.tangents[v], 0.0f);
  }
  if (n) {
    const float l = glm::length(*n);
    if (l > 1e-20f) *n /= l;
  }
}

}  // namespace

bool canRedeformVertices(const Model& model, const SkinnedDraw& draw, const Pose&, Method method) {
  if (method->precompute || method->gpuDrawsCpuResult) return false;
  return draw.skin >= 0 && draw.skin < static_cast<int>(model.skins.size());
}

bool redeformVertices(const Model& model, const std::vector<SkinnedDraw>& draws, size_t draw, const Pose& pose,
                      const DeformOptions& opt, const std::vector<uint32_t>& vertices, DeformedPrimitive& out) {
  if (draw >= draws.size() || !canRedeformVertices(model, draws[draw], pose, opt.method)) return false;
  const SkinnedDraw& d = draws[draw];
  const Primitive& prim = model.meshes[model.nodes[d.node].mesh].primitives[d.primitive];
  const size_t nv = prim.vertexCount();
  if (out.positions.size() != nv || (!prim.normals.empty() && out.normals.size() != nv) ||
      (!prim.tangents.empty() && out.tangents.size() != nv))
    return false;
  if (vertices.empty()) return true;
  const JointFrame frame(jointMatrices(model, d.skin, worldTransforms(model, pose)));
  const std::vector<float> noMorph;
  const std::vector<float>& morph = d.node < static_cast<int>(pose.morphWeights.size()) ? pose.morphWeights[d.node] : noMorph;

  // The vertices gathered into a small job, skinned, and put back.
  const int k = prim.influences;
  const uint16_t* joints = d.joints(model);
  const size_t n = vertices.size();
  std::vector<glm::vec3> pos(n), nrm(prim.normals.empty() ? 0 : n), outPos(n), outNrm(nrm.size());
  std::vector<glm::vec4> tan(prim.tangents.empty() ? 0 : n), outTan(tan.size());
  std::vector<uint16_t> jnt(n * k);
  std::vector<float> wts(n * k);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t v = vertices[i];
    if (v >= nv) return false;
    pos[i] = prim.positions[v];
    if (!nrm.empty()) nrm[i] = prim.normals[v];
    if (!tan.empty()) tan[i] = prim.tangents[v];
    morphVertex(prim, morph, v, pos[i], nrm.empty() ? nullptr : &nrm[i], tan.empty() ? nullptr : &tan[i]);
    std::copy_n(joints + size_t(v) * k, k, jnt.begin() + i * k);
    std::copy_n(prim.weights.begin() + size_t(v) * k, k, wts.begin() + i * k);
  }
  SkinningJob job;
  job.vertexCount = n;
  job.influences = k;
  job.positions = pos.data();
  job.normals = nrm.empty() ? nullptr : nrm.data();
  job.tangents = tan.empty() ? nullptr : tan.data();
  job.joints = jnt.data();
  job.weights = wts.data();
  job.outPositions = outPos.data();
  job.outNormals = nrm.empty() ? nullptr : outNrm.data();
  job.outTangents = tan.empty() ? nullptr : outTan.data();
  runMethod(opt.method, job, frame, nullptr, opt.kernel == Kernel::Reference, 1);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t v = vertices[i];
    out.positions[v] = outPos[i];
    if (!nrm.empty()) out.normals[v] = outNrm[i];
    if (!tan.empty()) out.tangents[v] = outTan[i];
  }
  return true;
}

void updateDrawJoints(const Model& model, std::vector<SkinnedDraw>& draws, int mesh, int primitive,
                      const std::vector<uint32_t>& vertices) {
  for (SkinnedDraw& d : draws) {
    if (d.primitive != primitive || model.nodes[d.node].mesh != mesh) continue;
    const Primitive& prim = model.meshes[mesh].primitives[primitive];
    const size_t k = static_cast<size_t>(prim.influences);
    const uint16_t rootSlot = static_cast<uint16_t>(model.skins[d.skin].joints.size());
    bool follows = false;
    for (uint32_t v : vertices)
      for (size_t i = 0; i < k && size_t(v) * k + i < prim.joints.size(); ++i) follows |= prim.joints[v * k + i] == kFollowRoot;
    if (d.resolvedJoints.empty() && !follows) continue;
    if (d.resolvedJoints.size() != prim.joints.size()) {
      d.resolvedJoints = prim.joints;
      for (auto& j : d.resolvedJoints)
        if (j == kFollowRoot) j = rootSlot;
      continue;
    }
    for (uint32_t v : vertices)
      for (size_t i = 0; i < k && size_t(v) * k + i < prim.joints.size(); ++i) {
        const uint16_t j = prim.joints[v * k + i];
        d.resolvedJoints[v * k + i] = j == kFollowRoot ? rootSlot : j;
      }
  }
}

}  // namespace skin
