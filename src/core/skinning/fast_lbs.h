#pragma once
// Internal to the fast kernels: LBS on a block of eight vertices.
#include "core/skinning/fast_simd.h"
#include "core/skinning/job.h"

namespace skin::fast {

// The blended matrices of a block, one vertex per lane: M[col][row] at [3 * col + row].
struct LbsBlend {
  v8sf m[12];
};

// Adds w * M to the blend (a|b) = (c0|c1),(c2|c3).
SKIN_INLINE void blendMatrix(const char* m, const v8sf& w, v8sf& a, v8sf& b) {
  a += w * load8(m);
  b += w * load8(m + 32);
}

template <int KS, Target T>
SKIN_INLINE void lbsBlend(const SkinningJob& job, const char* palette, size_t v0, LbsBlend& out) {
  const int k = KS ? KS : job.influences;
  v8sf c01[kLanes], c23[kLanes];  // per vertex: the blended (c0|c1) and (c2|c3)
  for (int i = 0; i < kLanes; ++i) {
    const uint16_t* jv = job.joints + (v0 + i) * k;
    const float* wv = job.weights + (v0 + i) * k;
    v8sf a = {}, b = {};
    int s = 0;
    // Four slots at a time take one load for their joints and one for their weights: loads are
    // what limits this loop.
    for (; s + 4 <= k; s += 4) {
      v4hi j;
      std::memcpy(&j, jv + s, sizeof j);
      const v4sf w4 = load4(bytes(wv + s));
      const v8sf w = pair(w4, w4);  // each slot's weight is then one in-half shuffle
      blendMatrix(palette + sizeof(glm::mat4) * j[0], shuf<0, 0, 0, 0>(w, w), a, b);
      blendMatrix(palette + sizeof(glm::mat4) * j[1], shuf<1, 1, 1, 1>(w, w), a, b);
      blendMatrix(palette + sizeof(glm::mat4) * j[2], shuf<2, 2, 2, 2>(w, w), a, b);
      blendMatrix(palette + sizeof(glm::mat4) * j[3], shuf<3, 3, 3, 3>(w, w), a, b);
    }
    for (; s < k; ++s) blendMatrix(palette + sizeof(glm::mat4) * jv[s], v8sf{} + wv[s], a, b);
    c01[i] = a;
    c23[i] = b;
  }
  v8sf m01[kLanes], m23[kLanes];  // element [4 * col + row], one vertex per lane
  transpose8(c01, m01);
  transpose8(c23, m23);
  for (int r = 0; r < 3; ++r) {
    out.m[r] = m01[r];
    out.m[3 + r] = m01[4 + r];
    out.m[6 + r] = m23[r];
    out.m[9 + r] = m23[4 + r];
  }
}

SKIN_INLINE void lbsTransform(const SkinningJob& job, size_t v0, const LbsBlend& b) {
  const v8sf* m = b.m;
  const V3 translation{m[9], m[10], m[11]};
  storeVec3(job.outPositions + v0, mul(m, loadVec3(job.positions + v0)) + translation);
  if (job.normals) storeVec3(job.outNormals + v0, unit(mul(m, loadVec3(job.normals + v0))));
  if (job.tangents) {
    v8sf w;
    V3 t = loadVec4(job.tangents + v0, w);
    storeVec4(job.outTangents + v0, unit(mul(m, t)), w);
  }
}

}  // namespace skin::fast
