#pragma once
// Internal to the fast kernels: whole ranges of vertices, the partial last block padded.
#include <algorithm>
#include <vector>

#include "core/skinning/fast_dqs.h"
#include "core/skinning/fast_lbs.h"
#include "core/skinning/reference.h"

namespace skin::fast {


// The last, partial block of a range, padded with copies of its first vertex so that the block
// kernels need no lane masks.
struct TailBlock {
  glm::vec3 pos[kLanes], nrm[kLanes], outPos[kLanes], outNrm[kLanes];
  glm::vec4 tan[kLanes], outTan[kLanes];
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  SkinningJob job;

  TailBlock(const SkinningJob& src, size_t v0, size_t n) : job(src) {
    const size_t k = src.influences;
    joints.resize(kLanes * k);
    weights.resize(kLanes * k);
    for (size_t i = 0; i < kLanes; ++i) {
      size_t v = v0 + (i < n ? i : 0);
      pos[i] = src.positions[v];
      if (src.normals) nrm[i] = src.normals[v];
      if (src.tangents) tan[i] = src.tangents[v];
      std::copy_n(src.joints + v * k, k, joints.begin() + i * k);
      std::copy_n(src.weights + v * k, k, weights.begin() + i * k);
    }
    job.vertexCount = kLanes;
    job.positions = pos;
    job.normals = src.normals ? nrm : nullptr;
    job.tangents = src.tangents ? tan : nullptr;
    job.joints = joints.data();
    job.weights = weights.data();
    job.outPositions = outPos;
    job.outNormals = outNrm;
    job.outTangents = outTan;
  }
  void copyOut(const SkinningJob& dst, size_t v0, size_t n) const {
    std::copy_n(outPos, n, dst.outPositions + v0);
    if (dst.normals) std::copy_n(outNrm, n, dst.outNormals + v0);
    if (dst.tangents) std::copy_n(outTan, n, dst.outTangents + v0);
  }
};

template <int KS, Target T>
SKIN_INLINE void lbsRangeK(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  size_t v = b;
  for (; v + kLanes <= e; v += kLanes) {
    LbsBlend blend;
    lbsBlend<KS, T>(job, palette, v, blend);
    lbsTransform(job, v, blend);
  }
  if (v == e) return;
  TailBlock tail(job, v, e - v);
  LbsBlend blend;
  lbsBlend<KS, T>(tail.job, palette, 0, blend);
  lbsTransform(tail.job, 0, blend);
  tail.copyOut(job, v, e - v);
}

template <Target T>
SKIN_INLINE void lbsRangeAny(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  switch (job.influences) {
    case 4: return lbsRangeK<4, T>(job, palette, b, e);
    case 8: return lbsRangeK<8, T>(job, palette, b, e);
    default: return lbsRangeK<0, T>(job, palette, b, e);
  }
}

inline void reskinReflected(const SkinningJob& job, const DqsPalette& pal, size_t v0, unsigned lanes) {
  for (int i = 0; i < kLanes; ++i)
    if (lanes >> i & 1) lbsVertex(job, pal.matrices.data(), v0 + i);
}

template <int KS, Target T>
SKIN_INLINE void dqsRangeK(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  std::vector<DqSlot> slots(job.influences);
  size_t v = b;
  for (; v + kLanes <= e; v += kLanes)
    if (unsigned reflected = dqsBlock<KS, T>(job, pal, v, slots.data())) reskinReflected(job, pal, v, reflected);
  if (v == e) return;
  TailBlock tail(job, v, e - v);
  unsigned reflected = dqsBlock<KS, T>(tail.job, pal, 0, slots.data()) & ((1u << (e - v)) - 1);
  tail.copyOut(job, v, e - v);
  reskinReflected(job, pal, v, reflected);
}

template <Target T>
SKIN_INLINE void dqsRangeAny(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  switch (job.influences) {
    case 4: return dqsRangeK<4, T>(job, pal, b, e);
    case 8: return dqsRangeK<8, T>(job, pal, b, e);
    default: return dqsRangeK<0, T>(job, pal, b, e);
  }
}

}  // namespace skin::fast
