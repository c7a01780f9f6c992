#pragma once
// Internal to the fast kernels: whole ranges of vertices, the partial last block padded. The
// kernels (fast_lbs.h, fast_dqs.h) work on blocks of eight vertices, one vertex per lane of an
// 8-float vector. Measured on the machine they were tuned on, loads limit them most, then
// instruction count (hence one load for four joint indices, and rows loaded whole).
//
// The joint data needs no repacking: a glm::mat4 is (c0|c1),(c2|c3) and a DualQuat is
// (real|dual), each a whole number of 8-float vectors. Sums with a per-vertex scalar weight (LBS
// matrices, DQS stretch) are formed per vertex in that form, where the weight is a broadcast, and
// then transposed to one vertex per lane. The DQS rigid parts are transposed first instead,
// because the hemisphere test needs a dot product per influence, which is a plain multiply-add
// with one vertex per lane. Everything after the blend (transforms, cross products, normalising)
// then runs with one vertex per lane and no horizontal operations.
//
// Tried for issue 14 and measured slower or no better (bench/skinning_bench.cpp, one thread, CPU
// time, the best of alternating runs, on a shared 2-core Xeon with AVX-512), so not kept: on the
// AVX-512 path a whole matrix per 16-float vector with the weight broadcast from memory (LBS,
// 0-12% slower); weights broadcast from memory instead of in-register shuffles (LBS AVX2, 5-11%
// slower); non-temporal stores of the outputs (7% faster at 1M vertices K = 4, 4-11% slower
// elsewhere); for DQS, transposing only the rotations and blending whole dual quaternions per
// vertex (4-14% slower), four joint indices per load (0-15% slower), the pivot found from the
// weights first so that nothing is stored per slot (within noise, +10% to -8%); rsqrt with a
// Newton step for the normalisations (1-20% slower: the square roots are not what limits).
//
// Tried in round 2 of issue 14 item 6 (the same kernels built side by side with these, one thread,
// the best thread-CPU time of 10-15 interleaved runs, 100k vertices, K = 8 unless said; on the
// shared 2-core Xeon with AVX-512) and not kept:
// - DQS blended per vertex (AoS), each DualQuat loaded whole and multiply-added with its weight
//   broadcast, the pivot found by a max butterfly and movmskps, the hemisphere dots by one tree
//   of horizontal adds for four or eight slots, then one transpose per block: 1.6x slower
//   (AVX2: 1.93 ms against 1.19 at K = 8, 1.17 against 0.75 at K = 4); with the signed weights
//   broadcast from memory 1.2-1.65x slower; with the pivot and signs in a first loop over the
//   eight vertices and the blends in a second (shorter independent chains) 1.08-1.26x slower.
// - DQS rotations transposed (for the dots and their blend), dual parts blended per vertex:
//   4-5% slower at K = 8, within noise at K = 4.
// - DQS on the AVX-512 path with 16-float vectors (a slot as four vectors of (real | dual) per
//   four vertices: 8 shuffles and 4 multiply-adds a slot instead of 24 and 8): within noise at
//   K = 8, 8% slower at K = 4.
// - DQS in one pass (the pivot from the weights first, each slot transposed and blended at once,
//   nothing stored per slot): within noise, as in round 1; each slot's rows loaded as 128-bit
//   halves (the lane-crossing step done by the loads): within noise.
// - LBS at K = 8 with two accumulators of four slots each: within noise (-2% to +2%).
// With the transposes removed altogether (wrong results, as a bound) DQS K = 8 took 0.83-0.94
// ms against 1.10-1.15, still 1.7-1.9x LBS at K = 4: what is left is the loads, the index
// arithmetic and the arithmetic of the blend itself, which LBS at K = 4 does not have.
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
