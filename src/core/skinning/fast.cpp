// The fast kernels work on blocks of eight vertices, one vertex per lane of an 8-float vector.
// Measured on the machine they were tuned on, loads limit them most, then instruction count
// (hence one load for four joint indices, and rows loaded whole).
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
#include "core/skinning/fast.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "core/skinning/reference.h"
#include "core/util/parallel_for.h"

namespace skin {
namespace {

// GCC notes that 32-byte vector arguments change the ABI without AVX. The helpers taking them are
// always inlined into the AVX2 kernels, so no vector ever crosses a real call.
#pragma GCC diagnostic ignored "-Wpsabi"

// The kernels are written for 8-float vectors, i.e. AVX2. Where GCC has to emulate those
// (baseline x86-64, 128-bit NEON) it makes code slower than the scalar reference, so there the
// reference runs per vertex instead. The same templates are compiled twice, into entry points
// with the AVX2 and the AVX-512 target: the helpers are all inlined, so each copy is generated
// for its instruction set (AVX-512VL adds 32 vector registers, mask registers for the selects
// and two-source shuffles).
#if defined(__x86_64__)
#define SKIN_AVX2 __attribute__((target("avx2,fma")))
#define SKIN_AVX512 __attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")))
constexpr bool kX86 = true;
#else
#define SKIN_AVX2
#define SKIN_AVX512
constexpr bool kX86 = false;
#endif
#define SKIN_INLINE [[gnu::always_inline]] inline
#define SKIN_INLINE_LAMBDA __attribute__((always_inline))

typedef float v4sf __attribute__((vector_size(16)));
typedef float v8sf __attribute__((vector_size(32)));
typedef uint16_t v4hi __attribute__((vector_size(8)));
typedef int v8si __attribute__((vector_size(32)));

constexpr int kLanes = 8;
// Which copy of the kernels a template is compiled into (for code that differs between them).
enum class Target { Avx2, Avx512 };
static_assert(sizeof(glm::mat4) == 64 && sizeof(glm::mat3) == 36 && sizeof(DualQuat) == 32);
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec4) == 16);

// Byte pointers and memcpy: the data is arrays of glm structs, read as floats at any alignment.
SKIN_INLINE const char* bytes(const void* p) { return static_cast<const char*>(p); }
SKIN_INLINE v4sf load4(const char* p) {
  v4sf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SKIN_INLINE v8sf load8(const char* p) {
  v8sf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SKIN_INLINE void store4(void* p, v4sf v) { std::memcpy(p, &v, sizeof v); }
SKIN_INLINE void store8(void* p, const v8sf& v) { std::memcpy(p, &v, sizeof v); }
SKIN_INLINE v8sf pair(v4sf lo, v4sf hi) { return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7); }
SKIN_INLINE v4sf lo4(const v8sf& v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3); }
SKIN_INLINE v4sf hi4(const v8sf& v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7); }

SKIN_INLINE v8sf sqrt8(const v8sf& x) {
  // Vectorises to one sqrtps (fast.cpp is built with -fno-math-errno).
  v8sf r;
  for (int i = 0; i < kLanes; ++i) r[i] = std::sqrt(x[i]);
  return r;
}

// In each 128-bit half: (a[i0], a[i1], b[j0], b[j1]), the shufps pattern.
template <int i0, int i1, int j0, int j1>
SKIN_INLINE v8sf shuf(const v8sf& a, const v8sf& b) {
  return __builtin_shufflevector(a, b, i0, i1, 8 + j0, 8 + j1, 4 + i0, 4 + i1, 12 + j0, 12 + j1);
}

// Transposes the 4x4 matrix in each 128-bit half of r[0..3].
SKIN_INLINE void transpose4(v8sf r[4]) {
  v8sf t0 = __builtin_shufflevector(r[0], r[1], 0, 8, 1, 9, 4, 12, 5, 13);
  v8sf t1 = __builtin_shufflevector(r[2], r[3], 0, 8, 1, 9, 4, 12, 5, 13);
  v8sf t2 = __builtin_shufflevector(r[0], r[1], 2, 10, 3, 11, 6, 14, 7, 15);
  v8sf t3 = __builtin_shufflevector(r[2], r[3], 2, 10, 3, 11, 6, 14, 7, 15);
  r[0] = shuf<0, 1, 0, 1>(t0, t1);
  r[1] = shuf<2, 3, 2, 3>(t0, t1);
  r[2] = shuf<0, 1, 0, 1>(t2, t3);
  r[3] = shuf<2, 3, 2, 3>(t2, t3);
}

// out[c], lane i = float c at row[i] (c < 4).
SKIN_INLINE void gather4(const char* const row[kLanes], v8sf out[4]) {
  for (int i = 0; i < 4; ++i) out[i] = pair(load4(row[i]), load4(row[i + 4]));
  transpose4(out);
}

// out[c], lane i = in[i][c].
SKIN_INLINE void transpose8(const v8sf in[kLanes], v8sf out[kLanes]) {
  for (int i = 0; i < 4; ++i) {
    out[i] = __builtin_shufflevector(in[i], in[i + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    out[i + 4] = __builtin_shufflevector(in[i], in[i + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
  transpose4(out);
  transpose4(out + 4);
}

// Eight 3-vectors, one per lane.
struct V3 {
  v8sf x, y, z;
};
SKIN_INLINE V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
SKIN_INLINE V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
SKIN_INLINE V3 operator*(const v8sf& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
SKIN_INLINE V3 operator*(float s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
SKIN_INLINE V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// The factor the reference's unit() scales by: vectors of length <= 1e-30 stay as they are.
SKIN_INLINE v8sf invLength(const V3& v) {
  v8sf len = sqrt8(v.x * v.x + v.y * v.y + v.z * v.z);
  v8sf one = v8sf{} + 1.0f;
  return len > 1e-30f ? one / len : one;
}
SKIN_INLINE V3 unit(const V3& v) { return invLength(v) * v; }
// Column-major 3x3 matrices, one per lane: c[3 * col + row].
SKIN_INLINE V3 mul(const v8sf c[9], const V3& v) {
  return {c[0] * v.x + c[3] * v.y + c[6] * v.z, c[1] * v.x + c[4] * v.y + c[7] * v.z,
          c[2] * v.x + c[5] * v.y + c[8] * v.z};
}

SKIN_INLINE V3 loadVec3(const glm::vec3* p) {
  // 128-bit loads put vertices i and i+4 in the two halves, so only in-half shuffles follow.
  const char* b = bytes(p);
  v8sf m03 = pair(load4(b), load4(b + 48));       // x0 y0 z0 x1 | x4 y4 z4 x5
  v8sf m14 = pair(load4(b + 16), load4(b + 64));  // y1 z1 x2 y2 | y5 z5 x6 y6
  v8sf m25 = pair(load4(b + 32), load4(b + 80));  // z2 x3 y3 z3 | z6 x7 y7 z7
  v8sf xy = shuf<2, 3, 1, 2>(m14, m25);           // x2 y2 x3 y3
  v8sf yz = shuf<1, 2, 0, 1>(m03, m14);           // y0 z0 y1 z1
  return {shuf<0, 3, 0, 2>(m03, xy), shuf<0, 2, 1, 3>(yz, xy), shuf<1, 3, 0, 3>(yz, m25)};
}
SKIN_INLINE void storeVec3(glm::vec3* p, const V3& v) {
  v8sf xy = shuf<0, 2, 0, 2>(v.x, v.y);  // x0 x2 y0 y2
  v8sf yz = shuf<1, 3, 1, 3>(v.y, v.z);  // y1 y3 z1 z3
  v8sf zx = shuf<0, 2, 1, 3>(v.z, v.x);  // z0 z2 x1 x3
  v8sf m03 = shuf<0, 2, 0, 2>(xy, zx), m14 = shuf<0, 2, 1, 3>(yz, xy), m25 = shuf<1, 3, 1, 3>(zx, yz);
  char* b = reinterpret_cast<char*>(p);
  store8(b, __builtin_shufflevector(m03, m14, 0, 1, 2, 3, 8, 9, 10, 11));
  store8(b + 32, __builtin_shufflevector(m25, m03, 0, 1, 2, 3, 12, 13, 14, 15));
  store8(b + 64, __builtin_shufflevector(m14, m25, 4, 5, 6, 7, 12, 13, 14, 15));
}
// Tangents: xyz, and w for the handedness.
SKIN_INLINE V3 loadVec4(const glm::vec4* p, v8sf& w) {
  const char* b = bytes(p);
  v8sf r[4];
  for (int i = 0; i < 4; ++i) r[i] = pair(load4(b + 16 * i), load4(b + 16 * (i + 4)));
  transpose4(r);
  w = r[3];
  return {r[0], r[1], r[2]};
}
SKIN_INLINE void storeVec4(glm::vec4* p, const V3& v, const v8sf& w) {
  v8sf r[4] = {v.x, v.y, v.z, w};
  transpose4(r);
  for (int i = 0; i < 4; ++i) {
    store4(p + i, lo4(r[i]));
    store4(p + i + 4, hi4(r[i]));
  }
}

// Lane i: weights[i * k + s], for slots s .. s+3 (out[0..3]) or for slot s alone.
SKIN_INLINE void weights4(const float* wt, int k, int s, v8sf out[4]) {
  const char* row[kLanes];
  for (int i = 0; i < kLanes; ++i) row[i] = bytes(wt + i * k + s);
  gather4(row, out);
}
SKIN_INLINE v8sf weights1(const float* wt, int k, int s) {
  v8sf w;
  for (int i = 0; i < kLanes; ++i) w[i] = wt[i * k + s];
  return w;
}

// ---- LBS ----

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

// ---- DQS ----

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

// ---- ranges, tails and threads ----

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
SKIN_AVX2 void lbsRangeAvx2(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  lbsRangeAny<Target::Avx2>(job, palette, b, e);
}
SKIN_AVX512 void lbsRangeAvx512(const SkinningJob& job, const char* palette, size_t b, size_t e) {
  lbsRangeAny<Target::Avx512>(job, palette, b, e);
}

void reskinReflected(const SkinningJob& job, const DqsPalette& pal, size_t v0, unsigned lanes) {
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
SKIN_AVX2 void dqsRangeAvx2(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  dqsRangeAny<Target::Avx2>(job, pal, b, e);
}
SKIN_AVX512 void dqsRangeAvx512(const SkinningJob& job, const DqsPalette& pal, size_t b, size_t e) {
  dqsRangeAny<Target::Avx512>(job, pal, b, e);
}

bool cpuRuns(KernelIsa isa) {
  if (isa == KernelIsa::Reference) return true;
  if constexpr (kX86) {
    static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                               __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
    return isa == KernelIsa::Avx2 ? avx2 : avx512;
  }
  return false;
}

KernelIsa supportedAtMost(KernelIsa isa) {
  while (isa != KernelIsa::Reference && !cpuRuns(isa)) isa = static_cast<KernelIsa>(static_cast<int>(isa) - 1);
  return isa;
}

constexpr KernelIsa kAllIsas[] = {KernelIsa::Reference, KernelIsa::Avx2, KernelIsa::Avx512};

}  // namespace

const char* kernelIsaName(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::Reference: return "reference";
    case KernelIsa::Avx2: return "avx2";
    case KernelIsa::Avx512: return "avx512";
  }
  return "?";
}

bool kernelIsaSupported(KernelIsa isa) { return cpuRuns(isa); }

KernelIsa kernelIsa() {
  static const KernelIsa chosen = [] {
    KernelIsa cap = KernelIsa::Avx512;
    if (const char* env = std::getenv("SKINLAB_KERNEL_ISA"))
      for (KernelIsa isa : kAllIsas)
        if (std::strcmp(env, kernelIsaName(isa)) == 0) cap = isa;
    return supportedAtMost(cap);
  }();
  return chosen;
}

void skinLbs(const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads) {
  skinLbsOn(kernelIsa(), job, jointMatrices, threads);
}

void skinDqs(const SkinningJob& job, const DqsPalette& palette, int threads) {
  skinDqsOn(kernelIsa(), job, palette, threads);
}

void skinLbsOn(KernelIsa isa, const SkinningJob& job, const std::vector<glm::mat4>& jointMatrices, int threads) {
  isa = supportedAtMost(isa);
  const char* palette = bytes(jointMatrices.data());
  parallelFor(
      job.vertexCount, threads,
      [&](size_t b, size_t e) {
        switch (isa) {
          case KernelIsa::Avx512: return lbsRangeAvx512(job, palette, b, e);
          case KernelIsa::Avx2: return lbsRangeAvx2(job, palette, b, e);
          case KernelIsa::Reference: break;
        }
        for (size_t v = b; v < e; ++v) lbsVertex(job, jointMatrices.data(), v);
      },
      size_t(kLanes));
}

void skinDqsOn(KernelIsa isa, const SkinningJob& job, const DqsPalette& palette, int threads) {
  isa = supportedAtMost(isa);
  parallelFor(
      job.vertexCount, threads,
      [&](size_t b, size_t e) {
        switch (isa) {
          case KernelIsa::Avx512: return dqsRangeAvx512(job, palette, b, e);
          case KernelIsa::Avx2: return dqsRangeAvx2(job, palette, b, e);
          case KernelIsa::Reference: break;
        }
        for (size_t v = b; v < e; ++v) dqsVertex(job, palette, v);
      },
      size_t(kLanes));
}

}  // namespace skin
