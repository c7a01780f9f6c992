#pragma once
// Internal to the fast kernels: DQS on a block of eight vertices.
#include "core/skinning/fast_simd.h"
#include "core/skinning/job.h"
#include "core/skinning/palette.h"

namespace skin::fast {

// One influence slot of a block, one vertex per lane: the joint's dual quaternion and the weight.
// Explicitly aligned: these live on the heap, which std::allocator aligns as the file's baseline
// x86-64 sees the type (16 bytes for 32-byte vectors), while the AVX2 kernels use 32-byte aligned
// moves on them.
struct alignas(32) DqSlot {
  v8sf q[8];  // real x y z w, dual x y z w
  v8sf w;
};

SKIN_INLINE void gatherSlot(const char* rigid, const uint16_t* jt, int k, int s, DqSlot& slot) {
  v8sf row[kLanes];
  for (int i = 0; i < kLanes; ++i) row[i] = load8(rigid + sizeof(DualQuat) * jt[i * k + s]);
  transpose8(row, slot.q);
}

// Adds the slot to the blend br + eps bd, on the hemisphere of the pivot rotation q0.
SKIN_INLINE void blendSlot(const DqSlot& slot, const v8sf q0[4], v8sf br[4], v8sf bd[4]) {
  const v8sf* q = slot.q;
  v8sf dot = (q[0] * q0[0] + q[1] * q0[1]) + (q[2] * q0[2] + q[3] * q0[3]);
  const v8sf w = dot < 0.0f ? -slot.w : slot.w;
  for (int c = 0; c < 4; ++c) {
    br[c] += w * q[c];
    bd[c] += w * q[c + 4];
  }
}

// S = sum_k w_k S_k, one vertex per lane.
SKIN_INLINE void blendStretch(const char* stretch, const uint16_t* jt, const float* wt, int k, v8sf s[9]) {
  v8sf head[kLanes];  // per vertex: the first eight elements
  for (int i = 0; i < kLanes; ++i) {
    v8sf a = {};
    float last = 0.0f;
    for (int j = 0; j < k; ++j) {
      const char* m = stretch + sizeof(glm::mat3) * jt[i * k + j];
      float w = wt[i * k + j];
      a += w * load8(m);
      float m22;
      std::memcpy(&m22, m + 32, sizeof m22);
      last += w * m22;
    }
    head[i] = a;
    s[8][i] = last;
  }
  transpose8(head, s);
}

// Calls fn(s, w) for each slot s, with w its weights.
template <class Fn>
SKIN_INLINE void forEachSlot(const float* wt, int k, Fn&& fn) {
  int s = 0;
  for (; s + 4 <= k; s += 4) {
    v8sf w[4];
    weights4(wt, k, s, w);
    for (int j = 0; j < 4; ++j) fn(s + j, w[j]);
  }
  for (; s < k; ++s) fn(s, weights1(wt, k, s));
}

// Returns the lanes whose vertex touches a reflected joint; the caller reskins those with LBS.
template <int KS, Target T>
SKIN_INLINE unsigned dqsBlock(const SkinningJob& job, const DqsPalette& pal, size_t v0, DqSlot* slots) {
  const int k = KS ? KS : job.influences;
  const uint16_t* jt = job.joints + v0 * k;
  const float* wt = job.weights + v0 * k;
  const char* rigid = bytes(pal.rigid.data());

  // Two passes, as the hemisphere test needs the pivot (the first slot of largest weight): the
  // first transposes every slot into `slots` and keeps the pivot's rotation per lane by blending,
  // the second blends. Picking the pivot across lanes avoids a scalar scan of the weights, which
  // mispredicts about once a vertex with random weights.
  v8sf best = v8sf{} - INFINITY, q0[4] = {};
  forEachSlot(wt, k, [&](int s, const v8sf& w) SKIN_INLINE_LAMBDA {
    DqSlot& slot = slots[s];
    gatherSlot(rigid, jt, k, s, slot);
    slot.w = w;
    v8si larger = w > best;
    best = larger ? w : best;
    for (int c = 0; c < 4; ++c) q0[c] = larger ? slot.q[c] : q0[c];
  });
  v8sf br[4] = {}, bd[4] = {};
  for (int s = 0; s < k; ++s) blendSlot(slots[s], q0, br, bd);

  unsigned reflected = 0;
  if (pal.anyReflected)
    for (int i = 0; i < kLanes * k; ++i)
      if (pal.reflected[jt[i]] && wt[i] != 0.0f) reflected |= 1u << (i / k);

  // The blend b is used unnormalised: with n2 = |b.real|^2, the rotation by b/|b| is
  // p + (2/n2) r x (r x p + w p) and the translation (2/n2)(w d - dw r + r x d), so no square
  // root is needed, and the divide runs alongside the cross products.
  const V3 r{br[0], br[1], br[2]}, d{bd[0], bd[1], bd[2]};
  const v8sf k2 = 2.0f / (br[0] * br[0] + br[1] * br[1] + br[2] * br[2] + br[3] * br[3]);
  const V3 translationByK2 = br[3] * d - bd[3] * r + cross(r, d);
  auto turn = [&](const V3& v) SKIN_INLINE_LAMBDA { return cross(r, cross(r, v) + br[3] * v); };

  V3 p = loadVec3(job.positions + v0), n{}, t{};
  v8sf tw{};
  if (job.normals) n = loadVec3(job.normals + v0);
  if (job.tangents) t = loadVec4(job.tangents + v0, tw);
  // Identity and Uniform need no S on normals and tangents: the cofactor of s*I is s^2*I, and
  // both are normalised.
  if (pal.stretchKind == StretchKind::Uniform) {
    p = pal.uniformScale * p;
  } else if (pal.stretchKind == StretchKind::General) {
    v8sf sm[9];
    blendStretch(bytes(pal.stretch.data()), jt, wt, k, sm);
    const V3 c0{sm[0], sm[1], sm[2]}, c1{sm[3], sm[4], sm[5]}, c2{sm[6], sm[7], sm[8]};
    const V3 a = cross(c1, c2), b = cross(c2, c0), c = cross(c0, c1);
    const v8sf cof[9] = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z};
    p = mul(sm, p);
    n = mul(cof, n);
    t = mul(sm, t);
  }
  // Rotations keep lengths, so normals and tangents are normalised by their length before it.
  storeVec3(job.outPositions + v0, p + k2 * (turn(p) + translationByK2));
  if (job.normals) storeVec3(job.outNormals + v0, invLength(n) * (n + k2 * turn(n)));
  if (job.tangents) storeVec4(job.outTangents + v0, invLength(t) * (t + k2 * turn(t)), tw);
  return reflected;
}

}  // namespace skin::fast
