#include "core/motion/retarget_pairing.h"

#include <algorithm>
#include <cmath>

#include <glm/gtx/quaternion.hpp>

#include "core/motion/humanoid.h"
#include "core/rig/pose.h"

namespace skin::retargeting {

glm::quat rotationOf(const glm::mat4& m) {
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const float l = glm::length(r[c]);
    r[c] = l > 0 ? r[c] / l : glm::vec3(c == 0, c == 1, c == 2);
  }
  if (glm::determinant(r) < 0) r[0] = -r[0];
  return safeNormalize(glm::quat_cast(r));
}

int Pairing::jointOf(const std::string& bone) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (!bone.empty() && joints[i].bone == bone) return static_cast<int>(i);
  return -1;
}

namespace {

bool isAbove(const Model& m, int a, int b) {
  for (int p = m.nodes[b].parent; p >= 0; p = m.nodes[p].parent)
    if (p == a) return true;
  return false;
}

// Extent of a model's rest node positions: what "zero length" is measured against.
float sizeOf(const std::vector<glm::mat4>& world) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& w : world) lo = glm::min(lo, positionOf(w)), hi = glm::max(hi, positionOf(w));
  return world.empty() ? 1.0f : std::max(glm::length(hi - lo), 1e-6f);
}

std::vector<char> jointFlags(const Model& m) {
  std::vector<char> out(m.nodes.size(), m.skins.empty());
  for (const Skin& s : m.skins)
    for (int j : s.joints) out[j] = 1;
  return out;
}

// The point a joint without a mapped child points at: its child joints (else children without a
// mesh) away from it (a child on the joint may turn by itself: CMU's lhand on the wrist); where
// several share a point (RobotExpressive's three palms at the wrist) that point, else the farthest.
int ownDirectionNode(const Model& m, const std::vector<glm::mat4>& world, const std::vector<char>& isJoint, int node,
                     float eps) {
  std::vector<int> pool;
  const glm::vec3 p = positionOf(world[node]);
  for (int pass = 0; pass < 2 && pool.empty(); ++pass)
    for (int c : m.nodes[node].children)
      if ((pass == 0 ? isJoint[c] != 0 : m.nodes[c].mesh < 0) && glm::length(positionOf(world[c]) - p) > eps)
        pool.push_back(c);
  int best = -1, bestCount = -1;
  float bestDistance = -1;
  for (int a : pool) {
    int count = 0;
    for (int b : pool) count += glm::length(positionOf(world[a]) - positionOf(world[b])) <= eps;
    const float d = glm::length(positionOf(world[a]) - p);
    if (count > bestCount || (count == bestCount && d > bestDistance)) best = a, bestCount = count, bestDistance = d;
  }
  return best;
}

const std::string& nextBone(const std::string& bone) {
  static const std::string none;
  const int b = humanoidBoneIndex(bone);
  static std::vector<std::string> next;
  if (next.empty())
    for (const HumanoidBone& h : humanoidBones()) next.push_back(h.next);
  return b < 0 ? none : next[b];
}

const std::string& parentBone(const std::string& bone) {
  static const std::string none;
  const int b = humanoidBoneIndex(bone);
  static std::vector<std::string> parent;
  if (parent.empty())
    for (const HumanoidBone& h : humanoidBones()) parent.push_back(h.parent);
  return b < 0 ? none : parent[b];
}

}  // namespace

Pairing pairSkeletons(const Model& source, const Model& target, const JointMap& map, int skin,
                      std::vector<std::string>& notes) {
  Pairing out;
  out.sourceRest = worldTransforms(source, restPose(source));
  out.targetRest = worldTransforms(target, restPose(target));
  const auto& ws0 = out.sourceRest;
  const auto& wt0 = out.targetRest;
  const float sEps = 1e-4f * sizeOf(ws0), tEps = 1e-4f * sizeOf(wt0);
  const std::vector<char> sJoint = jointFlags(source), tJoint = jointFlags(target);
  std::vector<char> inSkin(target.nodes.size(), 1);
  if (skin >= 0 && skin < static_cast<int>(target.skins.size())) {
    inSkin.assign(target.nodes.size(), 0);
    for (int j : target.skins[skin].joints) inSkin[j] = 1;
  }

  // The entries, with bones for custom pairs where the source's names and structure say one.
  const HumanoidMatch sourceBones = matchHumanoid(source);
  auto& joints = out.joints;
  std::vector<char> targetUsed(target.nodes.size(), 0);
  for (const JointMapEntry& e : map.entries) {
    DrivenJoint d;
    d.bone = e.bone;
    d.s = findJointNode(source, e.source);
    d.t = findJointNode(target, e.target);
    if (d.s < 0 || d.t < 0) continue;
    if (!inSkin[d.t]) {
      notes.push_back("'" + e.target + "' is not a joint of skin " + std::to_string(skin) + ": left at rest");
      continue;
    }
    if (targetUsed[d.t]) continue;
    targetUsed[d.t] = 1;
    if (d.bone.empty())
      for (size_t b = 0; b < humanoidBones().size(); ++b)
        if (sourceBones.node[b] == d.s) d.bone = humanoidBones()[b].name;
    joints.push_back(d);
  }
  {  // two entries claiming one bone: neither has it
    std::vector<std::string> claimed;
    for (const DrivenJoint& a : joints) claimed.push_back(a.bone);
    for (DrivenJoint& a : joints)
      if (!a.bone.empty() && std::count(claimed.begin(), claimed.end(), a.bone) > 1) a.bone.clear();
  }
  auto sLen = [&](int a, int b) { return glm::length(positionOf(ws0[b]) - positionOf(ws0[a])); };
  auto tLen = [&](int a, int b) { return glm::length(positionOf(wt0[b]) - positionOf(wt0[a])); };

  // Bone directions, rigid with the joint on both sides: the next humanoid bone mapped on both
  // (unmapped ones skipped), unless that one sits on the joint on either side (CMU's lowerback
  // on the hips: no bone to compare); custom pairs: the nearest entry below on both sides; chain
  // ends and joints whose chain continues unmapped: their own child (the hand's End Site, the
  // palms at RobotExpressive's wrist). A joint without a direction takes its parent's alignment.
  for (DrivenJoint& d : joints) {
    bool blocked = false;
    if (humanoidBoneIndex(d.bone) >= 0) {
      for (std::string next = nextBone(d.bone); !next.empty() && d.sDir < 0 && !blocked; next = nextBone(next)) {
        const int c = out.jointOf(next);
        if (c < 0) continue;
        if (sLen(d.s, joints[c].s) > sEps && tLen(d.t, joints[c].t) > tEps) d.sDir = joints[c].s, d.tDir = joints[c].t;
        else blocked = true;
      }
    } else {
      int bestDepth = 1 << 30;
      for (const DrivenJoint& c : joints) {
        if (!isAbove(source, d.s, c.s) || !isAbove(target, d.t, c.t) || sLen(d.s, c.s) <= sEps || tLen(d.t, c.t) <= tEps)
          continue;
        int depth = 0;
        for (int p = source.nodes[c.s].parent; p != d.s; p = source.nodes[p].parent) ++depth;
        if (depth < bestDepth) bestDepth = depth, d.sDir = c.s, d.tDir = c.t;
      }
    }
    if (d.sDir < 0 && !blocked) {
      d.sDir = ownDirectionNode(source, ws0, sJoint, d.s, sEps);
      d.tDir = ownDirectionNode(target, wt0, tJoint, d.t, tEps);
      if (d.sDir < 0 || d.tDir < 0) d.sDir = d.tDir = -1;
    }
    // The humanoid parent: its alignment for a joint without a direction; the joint moves with it
    // where the target's hierarchy does not (RobotExpressive's feet are IK targets under the root).
    for (std::string up = parentBone(d.bone); !up.empty() && d.alignParent < 0; up = parentBone(up)) d.alignParent = out.jointOf(up);
    if (d.alignParent >= 0) {
      const int p = joints[d.alignParent].t;
      if (!isAbove(target, p, d.t) && !isAbove(target, d.t, p)) d.attachedTo = d.alignParent;
    }
    for (int p = target.nodes[d.t].parent; p >= 0 && d.alignParent < 0; p = target.nodes[p].parent)
      for (size_t c = 0; c < joints.size(); ++c)
        if (joints[c].t == p) d.alignParent = static_cast<int>(c);
  }

  // Each character's frame at rest, in world space.
  auto frameOf = [&](bool src, CharacterFrame& f) -> bool {
    const auto& w = src ? ws0 : wt0;
    auto nodeOf = [&](const std::string& bone) {
      const int e = out.jointOf(bone);
      return e < 0 ? -1 : src ? joints[e].s : joints[e].t;
    };
    const int hips = nodeOf("hips");
    int top = -1;
    for (const char* b : {"head", "neck", "upperChest", "chest", "spine"})
      if (top < 0) top = nodeOf(b);
    int left = -1, right = -1;
    for (const char* pair : {"UpperLeg", "UpperArm", "Shoulder"})
      if (left < 0 || right < 0) left = nodeOf(std::string("left") + pair), right = nodeOf(std::string("right") + pair);
    if (hips < 0 || top < 0 || left < 0 || right < 0) return false;
    const glm::vec3 up = positionOf(w[top]) - positionOf(w[hips]);
    glm::vec3 side = positionOf(w[left]) - positionOf(w[right]);
    if (!(glm::length(up) > 0)) return false;
    // Up is the world axis nearest hips -> head: a figure's spine leans a little (RobotExpressive's
    // by 4 degrees), and heights measured along it would climb as the figure walks away.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(up[a]) > std::abs(up[axis])) axis = a;
    f.up = glm::vec3(0);
    f.up[axis] = up[axis] > 0 ? 1.0f : -1.0f;
    side -= glm::dot(side, f.up) * f.up;
    if (!(glm::length(side) > 1e-6f * glm::length(up))) return false;
    f.side = glm::normalize(side);
    f.front = glm::cross(f.side, f.up);
    return true;
  };
  if (frameOf(true, out.source) && frameOf(false, out.target)) {
    const glm::mat3 ms(out.source.side, out.source.up, out.source.front), mt(out.target.side, out.target.up, out.target.front);
    out.G = safeNormalize(glm::quat_cast(mt * glm::transpose(ms)));
  } else {
    out.source = out.target = CharacterFrame{};
    notes.push_back("no hips, head and left/right pair mapped on both sides: the characters' frames are not aligned");
  }

  // Alignments, parents' before their children's (a parent's target node is higher up).
  std::vector<int> order(joints.size()), depth(joints.size(), 0);
  for (size_t i = 0; i < joints.size(); ++i) {
    order[i] = static_cast<int>(i);
    for (int p = target.nodes[joints[i].t].parent; p >= 0; p = target.nodes[p].parent) ++depth[i];
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  for (int i : order) {
    DrivenJoint& d = joints[i];
    if (d.sDir >= 0) {
      const glm::vec3 ds = glm::normalize(out.G * (positionOf(ws0[d.sDir]) - positionOf(ws0[d.s])));
      const glm::vec3 dt = glm::normalize(positionOf(wt0[d.tDir]) - positionOf(wt0[d.t]));
      d.align = glm::rotation(dt, ds);
    } else if (d.alignParent >= 0) {
      d.align = joints[d.alignParent].align;
    }
    d.afterSource = safeNormalize(glm::inverse(rotationOf(ws0[d.s])) * glm::inverse(out.G) * d.align * rotationOf(wt0[d.t]));
  }

  // Leg lengths (upper + lower leg, both sides' mean), else hip heights over the lowest foot.
  out.hips = out.jointOf("hips");
  for (const char* b : {"leftFoot", "rightFoot", "leftToes", "rightToes"})
    if (out.jointOf(b) >= 0) out.feet.push_back(out.jointOf(b));
  int sides = 0;
  for (const char* side : {"left", "right"}) {
    const int u = out.jointOf(side + std::string("UpperLeg")), l = out.jointOf(side + std::string("LowerLeg"));
    const int f = out.jointOf(side + std::string("Foot"));
    if (u < 0 || l < 0 || f < 0) continue;
    out.sourceLeg += sLen(joints[u].s, joints[l].s) + sLen(joints[l].s, joints[f].s);
    out.targetLeg += tLen(joints[u].t, joints[l].t) + tLen(joints[l].t, joints[f].t);
    ++sides;
  }
  if (sides) out.sourceLeg /= sides, out.targetLeg /= sides;
  if (!(out.sourceLeg > 0 && out.targetLeg > 0) && out.hips >= 0) {
    out.sourceLeg = out.targetLeg = 0;
    for (int f : out.feet) {
      out.sourceLeg = std::max(out.sourceLeg, double(glm::dot(positionOf(ws0[joints[out.hips].s]) - positionOf(ws0[joints[f].s]), out.source.up)));
      out.targetLeg = std::max(out.targetLeg, double(glm::dot(positionOf(wt0[joints[out.hips].t]) - positionOf(wt0[joints[f].t]), out.target.up)));
    }
  }
  if (!(out.sourceLeg > 0 && out.targetLeg > 0)) out.sourceLeg = out.targetLeg = 0;
  return out;
}

}  // namespace skin::retargeting
