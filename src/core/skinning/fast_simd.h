#pragma once
// Internal to the fast kernels (fast_avx2.cpp, fast_avx512.cpp): 8-float vectors in GCC vector
// extensions, one vertex per lane, and the loads, stores and transposes between the glm arrays
// and that form. Everything here is always inlined into the kernels' entry points, which carry
// the target attribute, so each copy is generated for its instruction set (AVX-512VL adds 32
// vector registers, mask registers for the selects and two-source shuffles). Only included on
// x86-64: elsewhere the reference kernels run.
#include <cmath>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

#include "core/math/dual_quat.h"

// GCC notes that 32-byte vector arguments change the ABI without AVX. The helpers taking them are
// always inlined into the AVX2 kernels, so no vector ever crosses a real call.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SKIN_AVX2 __attribute__((target("avx2,fma")))
#define SKIN_AVX512 __attribute__((target("avx2,fma,avx512f,avx512vl,avx512dq,avx512bw")))

namespace skin::fast {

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

}  // namespace skin::fast
