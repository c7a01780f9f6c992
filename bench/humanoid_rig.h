#pragma once
// A generated humanoid for the automatic-weights benchmarks: a Mixamo-like skeleton of 67 joints
// (hips, three spine joints, neck, head and its end, two eyes; per side shoulder, arm, forearm,
// hand and five fingers of three joints and a tip; per leg up-leg, leg, foot, toe and its end)
// and one closed, connected surface around it: the zero set of a smooth union of capsules
// (torso, head, limbs, separate fingers), polygonised by marching tetrahedra on a grid of
// `cell` metres (0.016: about 40k vertices). The bones are what skinBones would make of the
// joints (joint to child, several children to their centroid, a leaf half its parent's length
// along it), without the glTF around them.
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/model.h"
#include "core/weights/bones.h"

namespace skin::bench {

struct HumanoidRig {
  Primitive prim;
  std::vector<weights::Bone> bones;
};

namespace humanoid_detail {

struct Joint {
  int parent;
  glm::vec3 at;
  float radius;  // of the capsule along its bone; 0: none (the eyes sit inside the head)
};

struct Capsule {
  glm::vec3 a, b;
  float r;
  glm::vec3 lo, hi;  // its box, grown by the blend width
};

inline float capsuleDistance(const Capsule& c, const glm::vec3& p) {
  const glm::vec3 d = c.b - c.a;
  const float len2 = glm::dot(d, d);
  const float t = len2 > 0 ? std::clamp(glm::dot(p - c.a, d) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (c.a + d * t)) - c.r;
}

inline std::vector<Joint> skeleton() {
  std::vector<Joint> j;
  auto add = [&](int parent, glm::vec3 at, float r) {
    j.push_back({parent, at, r});
    return static_cast<int>(j.size()) - 1;
  };
  const int hips = add(-1, {0, 1.0f, 0}, 0.13f);
  const int spine = add(hips, {0, 1.1f, 0}, 0.13f);
  const int spine1 = add(spine, {0, 1.22f, 0}, 0.14f);
  const int spine2 = add(spine1, {0, 1.34f, 0}, 0.14f);
  const int neck = add(spine2, {0, 1.5f, 0}, 0.05f);
  const int head = add(neck, {0, 1.58f, 0}, 0.1f);
  add(head, {0, 1.8f, 0}, 0.0f);  // head top
  add(head, {-0.035f, 1.66f, 0.07f}, 0.0f);  // eyes
  add(head, {0.035f, 1.66f, 0.07f}, 0.0f);
  for (float s : {-1.0f, 1.0f}) {
    const int shoulder = add(spine2, {s * 0.06f, 1.45f, 0}, 0.06f);
    const int arm = add(shoulder, {s * 0.18f, 1.45f, 0}, 0.05f);
    const int forearm = add(arm, {s * 0.44f, 1.45f, 0}, 0.04f);
    const int hand = add(forearm, {s * 0.68f, 1.45f, 0}, 0.03f);
    for (int f = 0; f < 5; ++f) {
      // Four fingers side by side along z, the thumb forward and out.
      const bool thumb = f == 4;
      glm::vec3 base = thumb ? glm::vec3(s * 0.71f, 1.43f, 0.08f) : glm::vec3(s * 0.78f, 1.45f, -0.085f + 0.055f * f);
      const glm::vec3 dir = thumb ? glm::normalize(glm::vec3(s * 0.6f, 0, 0.8f)) : glm::vec3(s, 0, 0);
      int parent = hand;
      for (int k = 0; k < 4; ++k) {
        parent = add(parent, base, 0.018f);
        base += dir * (k == 0 ? 0.04f : 0.035f);
      }
    }
  }
  for (float s : {-1.0f, 1.0f}) {
    const int upLeg = add(hips, {s * 0.1f, 0.95f, 0}, 0.075f);
    const int leg = add(upLeg, {s * 0.1f, 0.52f, 0}, 0.055f);
    const int foot = add(leg, {s * 0.1f, 0.09f, 0}, 0.045f);
    const int toe = add(foot, {s * 0.1f, 0.04f, 0.12f}, 0.035f);
    add(toe, {s * 0.1f, 0.04f, 0.19f}, 0.0f);
  }
  return j;
}

}  // namespace humanoid_detail

inline HumanoidRig makeHumanoid(float cell = 0.016f) {
  using namespace humanoid_detail;
  const std::vector<Joint> joints = skeleton();
  const int nj = static_cast<int>(joints.size());
  HumanoidRig rig;
  // Bones as skinBones makes them.
  std::vector<std::vector<int>> children(nj);
  for (int i = 0; i < nj; ++i)
    if (joints[i].parent >= 0) children[joints[i].parent].push_back(i);
  for (int i = 0; i < nj; ++i) {
    weights::Bone b{i, joints[i].at, joints[i].at};
    if (!children[i].empty()) {
      glm::vec3 sum(0.0f);
      for (int c : children[i]) sum += joints[c].at;
      b.tail = sum / static_cast<float>(children[i].size());
    } else {
      const glm::vec3 up = joints[i].at - joints[joints[i].parent].at;
      b.tail = b.head + 0.5f * up;
    }
    rig.bones.push_back(b);
  }
  // Capsules: along each joint's bone to each child (the torso, limbs and fingers), a pelvis.
  const float blend = 0.008f;
  std::vector<Capsule> caps;
  auto capsule = [&](glm::vec3 a, glm::vec3 b, float r) {
    const float g = r + blend + 2 * cell;
    caps.push_back({a, b, r, glm::min(a, b) - glm::vec3(g), glm::max(a, b) + glm::vec3(g)});
  };
  for (int i = 0; i < nj; ++i)
    for (int c : children[i])
      if (joints[c].radius > 0 || joints[i].radius > 0) {
        const bool hipToLeg = joints[i].parent < 0 && joints[c].at.x != 0;
        if (!hipToLeg && joints[i].radius > 0) capsule(joints[i].at, joints[c].at, joints[i].radius);
      }
  for (int i = 0; i < nj; ++i)
    if (children[i].empty() && joints[i].radius > 0) capsule(joints[i].at, rig.bones[i].tail, joints[i].radius * 0.9f);
  capsule({-0.1f, 0.97f, 0}, {0.1f, 0.97f, 0}, 0.12f);  // pelvis
  capsule({0, 1.62f, 0.0f}, {0, 1.7f, 0.0f}, 0.1f);     // skull

  // The field on the grid: a smooth minimum of the capsules' distances.
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const Capsule& c : caps) {
    lo = glm::min(lo, c.lo);
    hi = glm::max(hi, c.hi);
  }
  const int nx = static_cast<int>(std::ceil((hi.x - lo.x) / cell)) + 1, ny = static_cast<int>(std::ceil((hi.y - lo.y) / cell)) + 1,
            nz = static_cast<int>(std::ceil((hi.z - lo.z) / cell)) + 1;
  auto index = [&](int x, int y, int z) { return (static_cast<size_t>(z) * ny + y) * nx + x; };
  auto pointAt = [&](int x, int y, int z) { return lo + cell * glm::vec3(x, y, z); };
  std::vector<float> field(static_cast<size_t>(nx) * ny * nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const glm::vec3 p = pointAt(x, y, z);
        // exp-sum smooth minimum, with only the capsules whose box holds p (the rest add ~0).
        double sum = 0;
        float nearest = 1e9f;
        for (const Capsule& c : caps)
          if (p.x >= c.lo.x && p.x <= c.hi.x && p.y >= c.lo.y && p.y <= c.hi.y && p.z >= c.lo.z && p.z <= c.hi.z) {
            const float d = capsuleDistance(c, p);
            nearest = std::min(nearest, d);
            sum += std::exp(-static_cast<double>(d) / blend);
          }
        field[index(x, y, z)] = sum > 0 ? static_cast<float>(-blend * std::log(sum)) : std::max(nearest, 1.0f);
      }

  // Marching tetrahedra: each cube in six tetrahedra around its 0-6 diagonal (the same split in
  // every cube, so neighbours' faces agree); a surface point per crossed grid edge, shared.
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static const int tets[6][4] = {{0, 5, 1, 6}, {0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}};
  Primitive& prim = rig.prim;
  std::unordered_map<uint64_t, uint32_t> edgePoint;
  auto edge = [&](size_t a, size_t b, const glm::vec3& pa, const glm::vec3& pb) -> uint32_t {
    const uint64_t key = a < b ? (static_cast<uint64_t>(a) << 32 | b) : (static_cast<uint64_t>(b) << 32 | a);
    auto [it, fresh] = edgePoint.try_emplace(key, static_cast<uint32_t>(prim.positions.size()));
    if (fresh) {
      const float fa = field[a], fb = field[b];
      const float t = std::clamp(fa / (fa - fb), 0.02f, 0.98f);
      prim.positions.push_back(pa + t * (pb - pa));
    }
    return it->second;
  };
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, const glm::vec3& outward) {
    const glm::vec3 n = glm::cross(prim.positions[b] - prim.positions[a], prim.positions[c] - prim.positions[a]);
    if (glm::dot(n, outward) < 0) std::swap(b, c);
    prim.indices.insert(prim.indices.end(), {a, b, c});
  };
  for (int z = 0; z + 1 < nz; ++z)
    for (int y = 0; y + 1 < ny; ++y)
      for (int x = 0; x + 1 < nx; ++x) {
        size_t id[8];
        glm::vec3 at[8];
        bool any = false, all = true;
        for (int c = 0; c < 8; ++c) {
          id[c] = index(x + corner[c][0], y + corner[c][1], z + corner[c][2]);
          at[c] = pointAt(x + corner[c][0], y + corner[c][1], z + corner[c][2]);
          const bool inside = field[id[c]] < 0;
          any = any || inside;
          all = all && inside;
        }
        if (!any || all) continue;
        for (const auto& t : tets) {
          int in[4], out[4], ni = 0, no = 0;
          for (int c : t) (field[id[c]] < 0 ? in[ni++] : out[no++]) = c;
          if (ni == 0 || no == 0) continue;
          glm::vec3 ci(0.0f), co(0.0f);
          for (int k = 0; k < ni; ++k) ci += at[in[k]] / static_cast<float>(ni);
          for (int k = 0; k < no; ++k) co += at[out[k]] / static_cast<float>(no);
          const glm::vec3 outward = co - ci;
          auto e = [&](int a, int b) { return edge(id[a], id[b], at[a], at[b]); };
          if (ni == 1) emit(e(in[0], out[0]), e(in[0], out[1]), e(in[0], out[2]), outward);
          else if (no == 1) emit(e(out[0], in[0]), e(out[0], in[1]), e(out[0], in[2]), outward);
          else {
            const uint32_t p0 = e(in[0], out[0]), p1 = e(in[0], out[1]), p2 = e(in[1], out[1]), p3 = e(in[1], out[0]);
            emit(p0, p1, p2, outward);
            emit(p0, p2, p3, outward);
          }
        }
      }
  return rig;
}

}  // namespace skin::bench
