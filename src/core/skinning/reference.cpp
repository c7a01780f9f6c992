#include "core/skinning/reference.h"

#include <cmath>

namespace skin {

std::string SkinningJob::validate(size_t paletteSize) const {
  if (influences < 1) return "influences must be at least 1";
  if (vertexCount && (!positions || !outPositions || !joints || !weights)) return "positions, joints, weights and outPositions are required";
  if (normals && !outNormals) return "normals given without outNormals";
  if (tangents && !outTangents) return "tangents given without outTangents";
  for (size_t i = 0; i < vertexCount * static_cast<size_t>(influences); ++i)
    if (joints[i] >= paletteSize)
      return "vertex " + std::to_string(i / influences) + " uses joint " + std::to_string(joints[i]) +
             ", the palette has " + std::to_string(paletteSize);
  return {};
}

namespace {
glm::vec3 unit(const glm::vec3& v) {
  float l = glm::length(v);
  return l > 1e-30f ? v / l : v;
}
glm::mat3 cofactor(const glm::mat3& m) {
  // Columns of the cofactor matrix: transforms normals like inverse-transpose, up to det.
  return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}
}  // namespace

void lbsVertex(const SkinningJob& job, const glm::mat4* palette, size_t v) {
  const int k = job.influences;
  glm::mat4 m(0.0f);
  for (int i = 0; i < k; ++i) {
    float w = job.weights[v * k + i];
    if (w != 0.0f) m += w * palette[job.joints[v * k + i]];
  }
  job.outPositions[v] = glm::vec3(m * glm::vec4(job.positions[v], 1.0f));
  glm::mat3 r(m);
  if (job.normals) job.outNormals[v] = unit(r * job.normals[v]);
  if (job.tangents) {
    const glm::vec4& t = job.tangents[v];
    job.outTangents[v] = glm::vec4(unit(r * glm::vec3(t)), t.w);
  }
}

void dqsVertex(const SkinningJob& job, const DqsPalette& pal, size_t v) {
  const int k = job.influences;
  const uint16_t* jv = &job.joints[v * k];
  const float* wv = &job.weights[v * k];
  int pivot = 0;
  for (int i = 0; i < k; ++i) {
    if (pal.reflected[jv[i]] && wv[i] != 0.0f) return lbsVertex(job, pal.matrices.data(), v);
    if (wv[i] > wv[pivot]) pivot = i;
  }
  const glm::quat q0 = pal.rigid[jv[pivot]].real;
  glm::quat br(0, 0, 0, 0), bd(0, 0, 0, 0);
  glm::mat3 s(0.0f);
  for (int i = 0; i < k; ++i) {
    if (wv[i] == 0.0f) continue;
    const DualQuat& q = pal.rigid[jv[i]];
    float w = glm::dot(q.real, q0) < 0.0f ? -wv[i] : wv[i];
    br = br + q.real * w;
    bd = bd + q.dual * w;
    s += wv[i] * pal.stretch[jv[i]];
  }
  float len = glm::length(br);
  br = br * (1.0f / len);
  bd = bd * (1.0f / len);
  const glm::vec3 r(br.x, br.y, br.z), d(bd.x, bd.y, bd.z);
  const glm::vec3 t = 2.0f * (br.w * d - bd.w * r + glm::cross(r, d));
  auto rotate = [&](const glm::vec3& p) { return p + 2.0f * glm::cross(r, glm::cross(r, p) + br.w * p); };
  job.outPositions[v] = rotate(s * job.positions[v]) + t;
  glm::mat3 cof = cofactor(s);
  if (job.normals) job.outNormals[v] = unit(rotate(cof * job.normals[v]));
  if (job.tangents) {
    // Tangents lie in the surface: they follow S itself, not its cofactor.
    const glm::vec4& tg = job.tangents[v];
    job.outTangents[v] = glm::vec4(unit(rotate(s * glm::vec3(tg))), tg.w);
  }
}

void skinLbsReference(const SkinningJob& job, const std::vector<glm::mat4>& palette) {
  for (size_t v = 0; v < job.vertexCount; ++v) lbsVertex(job, palette.data(), v);
}

void skinDqsReference(const SkinningJob& job, const DqsPalette& palette) {
  for (size_t v = 0; v < job.vertexCount; ++v) dqsVertex(job, palette, v);
}

}  // namespace skin
