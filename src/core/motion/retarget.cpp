#include "core/motion/retarget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/gtx/quaternion.hpp>

#include "core/anim/sample.h"
#include "core/motion/humanoid.h"
#include "core/rig/pose.h"
#include "core/util/text.h"

namespace skin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// More output keys than this (frames x driven joints) is no motion a rig can hold.
constexpr double kMaxKeys = 5e7;

glm::vec3 positionOf(const glm::mat4& m) { return glm::vec3(m[3]); }

// The rotation of a world matrix (scale removed; a mirrored one made proper).
glm::quat rotationOf(const glm::mat4& m) {
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const float l = glm::length(r[c]);
    r[c] = l > 0 ? r[c] / l : glm::vec3(c == 0, c == 1, c == 2);
  }
  if (glm::determinant(r) < 0) r[0] = -r[0];
  return safeNormalize(glm::quat_cast(r));
}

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

struct Driven {
  std::string bone;
  int s = -1, t = -1;        // source and target nodes
  int sDir = -1, tDir = -1;  // nodes the bone points at (-1: no direction)
  glm::quat afterSource{1, 0, 0, 0};  // Rs0^-1 G^-1 A Rt0: what the source's world rotation is multiplied by
  int parentEntry = -1;      // the entry of the humanoid parent, when the target joint is not below it
  int alignParent = -1;      // the entry whose alignment this one takes when it has no direction
  glm::quat align{1, 0, 0, 0};  // A: the target's rest bone direction onto G x the source's
};

struct Side3 {
  glm::vec3 up{0, 1, 0}, side{1, 0, 0}, front{0, 0, 1};
};

}  // namespace

Result<RetargetResult> retarget(const Model& source, const Animation& motion, const Model& target, const JointMap& map,
                                const RetargetOptions& options) {
  const std::string where = "retarget " + (motion.name.empty() ? fileNameOf(source.path) : "'" + motion.name + "'") +
                            " onto " + fileNameOf(target.path);
  if (Status v = validateJointMap(map, source, target, where); !v) return v.error();
  if (options.skin >= static_cast<int>(target.skins.size()))
    return Error{where + ": --skin " + std::to_string(options.skin) + ": the target has " +
                 std::to_string(target.skins.size()) + " skins"};
  if (!(options.fps >= 0) || options.fps > 1000 || !std::isfinite(options.fps))
    return Error{where + ": fps " + formatG9(options.fps) + ": expected 0 (the source's rate) up to 1000"};
  if (!(options.scale >= 0) || !std::isfinite(options.scale))
    return Error{where + ": scale " + formatG9(options.scale) + ": expected a positive number (0 = automatic)"};
  RetargetResult result;
  auto note = [&](std::string s) { result.notes.push_back(std::move(s)); };

  const Pose sRest = restPose(source), tRest = restPose(target);
  const std::vector<glm::mat4> ws0 = worldTransforms(source, sRest), wt0 = worldTransforms(target, tRest);
  const float sEps = 1e-4f * sizeOf(ws0), tEps = 1e-4f * sizeOf(wt0);
  std::vector<char> sJoint(source.nodes.size(), source.skins.empty()), tJoint(target.nodes.size(), target.skins.empty());
  for (const Skin& s : source.skins)
    for (int j : s.joints) sJoint[j] = 1;
  for (const Skin& s : target.skins)
    for (int j : s.joints) tJoint[j] = 1;
  std::vector<char> inSkin(target.nodes.size(), 1);
  if (options.skin >= 0) {
    inSkin.assign(target.nodes.size(), 0);
    for (int j : target.skins[options.skin].joints) inSkin[j] = 1;
  }

  // The entries, with bones for custom pairs where the source's name or structure says one.
  const HumanoidMatch sourceBones = matchHumanoid(source);
  std::vector<Driven> driven;
  std::vector<char> targetUsed(target.nodes.size(), 0);
  for (const JointMapEntry& e : map.entries) {
    Driven d;
    d.bone = e.bone;
    d.s = findJointNode(source, e.source);
    d.t = findJointNode(target, e.target);
    if (!inSkin[d.t]) {
      note("'" + e.target + "' is not a joint of skin " + std::to_string(options.skin) + ": left at rest");
      continue;
    }
    if (targetUsed[d.t]) continue;
    targetUsed[d.t] = 1;
    if (d.bone.empty())
      for (size_t b = 0; b < humanoidBones().size(); ++b)
        if (sourceBones.node[b] == d.s) d.bone = humanoidBones()[b].name;
    driven.push_back(d);
  }
  {  // two entries claiming one bone: neither has it
    std::vector<std::string> claimed;
    for (const Driven& a : driven) claimed.push_back(a.bone);
    for (Driven& a : driven)
      if (!a.bone.empty() && std::count(claimed.begin(), claimed.end(), a.bone) > 1) a.bone.clear();
  }
  auto entryOf = [&](const std::string& bone) -> int {
    for (size_t i = 0; i < driven.size(); ++i)
      if (!bone.empty() && driven[i].bone == bone) return static_cast<int>(i);
    return -1;
  };
  auto sLen = [&](int a, int b) { return glm::length(positionOf(ws0[b]) - positionOf(ws0[a])); };
  auto tLen = [&](int a, int b) { return glm::length(positionOf(wt0[b]) - positionOf(wt0[a])); };

  // Bone directions, rigid with the joint on both sides: the next humanoid bone mapped on both
  // (unmapped ones skipped), unless that one sits on the joint on either side (CMU's lowerback
  // on the hips: no bone to compare); custom pairs: the nearest entry below on both sides; chain
  // ends and joints whose chain continues unmapped: their own child (the hand's End Site, the
  // palms at RobotExpressive's wrist). A joint without a direction takes its parent's alignment.
  for (size_t i = 0; i < driven.size(); ++i) {
    Driven& d = driven[i];
    bool blocked = false;
    if (const int b = humanoidBoneIndex(d.bone); b >= 0) {
      for (std::string next = humanoidBones()[b].next; !next.empty() && d.sDir < 0 && !blocked;
           next = humanoidBones()[humanoidBoneIndex(next)].next) {
        const int c = entryOf(next);
        if (c < 0) continue;
        if (sLen(d.s, driven[c].s) > sEps && tLen(d.t, driven[c].t) > tEps) d.sDir = driven[c].s, d.tDir = driven[c].t;
        else blocked = true;
      }
    } else {
      int bestDepth = 1 << 30;
      for (const Driven& c : driven) {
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
    // The entry whose alignment a joint without a direction takes: its humanoid parent's, else
    // the nearest entry above it in the target.
    if (const int b = humanoidBoneIndex(d.bone); b >= 0)
      for (std::string up = humanoidBones()[b].parent; !up.empty() && d.alignParent < 0;
           up = humanoidBones()[humanoidBoneIndex(up)].parent)
        d.alignParent = entryOf(up);
    if (d.alignParent < 0)
      for (int p = target.nodes[d.t].parent; p >= 0 && d.alignParent < 0; p = target.nodes[p].parent)
        for (size_t c = 0; c < driven.size(); ++c)
          if (driven[c].t == p) d.alignParent = static_cast<int>(c);
    // The humanoid parent's entry, when the target joint does not hang below it.
    if (const int b = humanoidBoneIndex(d.bone); b >= 0) {
      for (std::string up = humanoidBones()[b].parent; !up.empty(); up = humanoidBones()[humanoidBoneIndex(up)].parent) {
        const int p = entryOf(up);
        if (p < 0) continue;
        if (!isAbove(target, driven[p].t, d.t) && !isAbove(target, d.t, driven[p].t)) d.parentEntry = p;
        break;
      }
    }
  }

  // Each character's frame at rest, in world space.
  auto frameOf = [&](bool src, Side3& f) -> bool {
    const auto& w = src ? ws0 : wt0;
    auto nodeOf = [&](const char* bone) {
      const int e = entryOf(bone);
      return e < 0 ? -1 : src ? driven[e].s : driven[e].t;
    };
    const int hips = nodeOf("hips");
    int top = -1;
    for (const char* b : {"head", "neck", "upperChest", "chest", "spine"})
      if (top < 0) top = nodeOf(b);
    int left = -1, right = -1;
    for (const char* pair : {"UpperLeg", "UpperArm", "Shoulder"})
      if (left < 0 || right < 0) left = nodeOf(("left" + std::string(pair)).c_str()), right = nodeOf(("right" + std::string(pair)).c_str());
    if (hips < 0 || top < 0 || left < 0 || right < 0) return false;
    const glm::vec3 up = positionOf(w[top]) - positionOf(w[hips]);
    glm::vec3 side = positionOf(w[left]) - positionOf(w[right]);
    if (glm::length(up) <= 0) return false;
    f.up = glm::normalize(up);
    side -= glm::dot(side, f.up) * f.up;
    if (glm::length(side) <= 1e-6f * glm::length(up)) return false;
    f.side = glm::normalize(side);
    f.front = glm::cross(f.side, f.up);
    return true;
  };
  Side3 sf, tf;
  glm::quat G(1, 0, 0, 0);
  if (frameOf(true, sf) && frameOf(false, tf)) {
    const glm::mat3 ms(sf.side, sf.up, sf.front), mt(tf.side, tf.up, tf.front);
    G = safeNormalize(glm::quat_cast(mt * glm::transpose(ms)));
  } else {
    note("no hips, head and left/right pair mapped on both sides: the characters' frames are not aligned");
  }
  // Alignments, parents' before their children's (a parent entry's target is higher up).
  std::vector<int> byDepth(driven.size());
  std::vector<int> depth(driven.size(), 0);
  for (size_t i = 0; i < driven.size(); ++i) {
    byDepth[i] = static_cast<int>(i);
    for (int p = target.nodes[driven[i].t].parent; p >= 0; p = target.nodes[p].parent) ++depth[i];
  }
  std::stable_sort(byDepth.begin(), byDepth.end(), [&](int a, int b) { return depth[a] < depth[b]; });
  for (int i : byDepth) {
    Driven& d = driven[i];
    if (d.sDir >= 0) {
      const glm::vec3 ds = glm::normalize(G * (positionOf(ws0[d.sDir]) - positionOf(ws0[d.s])));
      const glm::vec3 dt = glm::normalize(positionOf(wt0[d.tDir]) - positionOf(wt0[d.t]));
      d.align = glm::rotation(dt, ds);
    } else if (d.alignParent >= 0) {
      d.align = driven[d.alignParent].align;
    }
    d.afterSource = safeNormalize(glm::inverse(rotationOf(ws0[d.s])) * glm::inverse(G) * d.align * rotationOf(wt0[d.t]));
  }

  // Leg lengths: the root motion's scale and the foot skating's unit.
  auto legLength = [&](bool src) {
    double sum = 0;
    int sides = 0;
    for (const char* side : {"left", "right"}) {
      const int u = entryOf(side + std::string("UpperLeg")), l = entryOf(side + std::string("LowerLeg"));
      const int f = entryOf(side + std::string("Foot"));
      if (u < 0 || l < 0 || f < 0) continue;
      sum += src ? sLen(driven[u].s, driven[l].s) + sLen(driven[l].s, driven[f].s)
                 : tLen(driven[u].t, driven[l].t) + tLen(driven[l].t, driven[f].t);
      ++sides;
    }
    return sides ? sum / sides : 0.0;
  };
  double sLeg = legLength(true), tLeg = legLength(false);
  const int hipsEntry = entryOf("hips");
  std::vector<int> feet;  // entries touching the ground
  for (const char* b : {"leftFoot", "rightFoot", "leftToes", "rightToes"})
    if (entryOf(b) >= 0) feet.push_back(entryOf(b));
  if (!(sLeg > 0 && tLeg > 0) && hipsEntry >= 0 && !feet.empty()) {
    // Hip height over the lowest foot joint at rest.
    sLeg = tLeg = 0;
    for (int f : feet) {
      sLeg = std::max(sLeg, double(glm::dot(positionOf(ws0[driven[hipsEntry].s]) - positionOf(ws0[driven[f].s]), sf.up)));
      tLeg = std::max(tLeg, double(glm::dot(positionOf(wt0[driven[hipsEntry].t]) - positionOf(wt0[driven[f].t]), tf.up)));
    }
  }
  double scale = 1;
  if (options.scale > 0) {
    scale = options.scale;
    note("root motion scale " + formatG9(scale) + " (given)");
  } else if (sLeg > 0 && tLeg > 0) {
    scale = tLeg / sLeg;
    note("root motion scale " + formatG9(scale) + " (target leg " + formatG9(tLeg) + " / source leg " + formatG9(sLeg) + ")");
  } else {
    note("no legs mapped: root motion scale 1");
  }
  if (!(sLeg > 0 && tLeg > 0)) sLeg = tLeg = 0;

  // The output timeline.
  double fps = options.fps;
  if (fps <= 0) {
    std::vector<float> dts;
    for (const AnimSampler& s : motion.samplers)
      for (size_t k = 1; k < s.times.size(); ++k) dts.push_back(s.times[k] - s.times[k - 1]);
    if (!dts.empty()) {
      std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
      fps = dts[dts.size() / 2] > 0 ? 1.0 / dts[dts.size() / 2] : 30.0;
    } else {
      fps = 30;
    }
    fps = std::min(fps, 1000.0);
  }
  const double duration = std::max(0.0, double(motion.end) - double(motion.start));
  const double frameCount = std::floor(duration * fps + 1e-3) + 1;
  if (frameCount * double(driven.size() + 1) > kMaxKeys)
    return Error{where + ": " + formatG9(frameCount) + " frames at " + formatG9(fps) + " fps is more than a clip can hold; lower --fps"};
  const int frames = static_cast<int>(frameCount);
  result.report.fps = fps;
  result.report.frames = frames;
  result.report.scale = scale;
  if (driven.empty()) return Error{where + ": no joint is mapped (name them in a map file)"};

  // Source world transforms of the nodes that matter, per frame.
  std::vector<int> sNodes;
  std::vector<int> slot(source.nodes.size(), -1);
  for (const Driven& d : driven)
    for (int n : {d.s, d.sDir})
      if (n >= 0 && slot[n] < 0) slot[n] = static_cast<int>(sNodes.size()), sNodes.push_back(n);
  std::vector<glm::mat4> sWorld(static_cast<size_t>(frames) * sNodes.size());
  Pose pose = sRest;
  for (int f = 0; f < frames; ++f) {
    pose.local = sRest.local;
    const float t = static_cast<float>(std::min(double(motion.start) + f / fps, double(motion.end)));
    applyAnimation(source, motion, t, pose);
    const std::vector<glm::mat4> w = worldTransforms(source, pose);
    for (size_t i = 0; i < sNodes.size(); ++i) {
      sWorld[f * sNodes.size() + i] = w[sNodes[i]];
      if (!std::isfinite(w[sNodes[i]][3][0] + w[sNodes[i]][3][1] + w[sNodes[i]][3][2]))
        return Error{where + ": the motion is not finite at " + formatG9(t) + " s (" + source.nodes[sNodes[i]].name + ")"};
    }
  }
  auto sAt = [&](int f, int node) -> const glm::mat4& { return sWorld[f * sNodes.size() + slot[node]]; };

  // The ground: the lowest the source's feet get, and the target's feet at rest.
  double sGround = 0, tGround = 0;
  if (!feet.empty()) {
    sGround = tGround = 1e30;
    for (int f = 0; f < frames; ++f)
      for (int e : feet) sGround = std::min(sGround, double(glm::dot(positionOf(sAt(f, driven[e].s)), sf.up)));
    for (int e : feet) tGround = std::min(tGround, double(glm::dot(positionOf(wt0[driven[e].t]), tf.up)));
  } else if (hipsEntry >= 0) {
    note("no feet mapped: the hips keep their height offset from the source's");
    sGround = glm::dot(positionOf(ws0[driven[hipsEntry].s]), sf.up);
    tGround = glm::dot(positionOf(wt0[driven[hipsEntry].t]), tf.up);
  }

  // Solve the target frame by frame, parents first.
  std::vector<int> drivenOf(target.nodes.size(), -1);
  for (size_t i = 0; i < driven.size(); ++i) drivenOf[driven[i].t] = static_cast<int>(i);
  std::vector<char> inAttached(target.nodes.size(), 0);
  std::vector<int> attached;
  for (size_t i = 0; i < driven.size(); ++i)
    if (driven[i].parentEntry >= 0) attached.push_back(static_cast<int>(i));
  for (int n : target.nodeOrder) {
    const int p = target.nodes[n].parent;
    if ((drivenOf[n] >= 0 && driven[drivenOf[n]].parentEntry >= 0) || (p >= 0 && inAttached[p])) inAttached[n] = 1;
  }
  for (int a : attached)
    note("'" + target.nodes[driven[a].t].name + "' is not below '" + target.nodes[driven[driven[a].parentEntry].t].name +
         "' in the target: moved with it");
  std::vector<std::vector<Trs>> keys(frames);
  std::vector<std::vector<glm::mat4>> tWorld(frames);
  const glm::vec3 tHipsRest = hipsEntry >= 0 ? positionOf(wt0[driven[hipsEntry].t]) : glm::vec3(0);
  const glm::vec3 sHipsRest = hipsEntry >= 0 ? positionOf(ws0[driven[hipsEntry].s]) : glm::vec3(0);
  for (int f = 0; f < frames; ++f) {
    std::vector<Trs> local = tRest.local;
    std::vector<glm::mat4>& w = tWorld[f];
    w.assign(target.nodes.size(), glm::mat4(1));
    auto solve = [&](int n) {
      const int p = target.nodes[n].parent;
      const glm::mat4 parent = p >= 0 ? w[p] : glm::mat4(1);
      if (const int i = drivenOf[n]; i >= 0) {
        const Driven& d = driven[i];
        const glm::quat want = G * rotationOf(sAt(f, d.s)) * d.afterSource;
        local[n].rotation = safeNormalize(glm::inverse(rotationOf(parent)) * want);
        glm::vec3 at(0);
        bool place = false;
        if (i == hipsEntry) {
          const glm::vec3 ps = positionOf(sAt(f, d.s));
          glm::vec3 rel = ps - sHipsRest;
          rel -= glm::dot(rel, sf.up) * sf.up;
          const float height = static_cast<float>(tGround + scale * (glm::dot(ps, sf.up) - sGround));
          at = tHipsRest - glm::dot(tHipsRest, tf.up) * tf.up + static_cast<float>(scale) * (G * rel) + height * tf.up;
          place = true;
        } else if (d.parentEntry >= 0) {
          const int pt = driven[d.parentEntry].t;
          at = glm::vec3(w[pt] * glm::inverse(wt0[pt]) * glm::vec4(positionOf(wt0[n]), 1));
          place = true;
        }
        if (place) local[n].translation = glm::vec3(glm::inverse(parent) * glm::vec4(at, 1));
      }
      w[n] = parent * toMatrix(local[n]);
    };
    for (int n : target.nodeOrder)
      if (!inAttached[n]) solve(n);
    for (int n : target.nodeOrder)
      if (inAttached[n]) solve(n);
    keys[f] = std::move(local);
  }

  // The clip.
  Animation& clip = result.clip;
  clip.name = motion.name.empty() ? "retargeted" : motion.name;
  clip.fileIndex = -1;
  clip.edited = true;
  clip.start = 0;
  clip.end = static_cast<float>((frames - 1) / fps);
  std::vector<float> times(frames);
  for (int f = 0; f < frames; ++f) times[f] = static_cast<float>(f / fps);
  for (int n : target.nodeOrder) {
    const int i = drivenOf[n];
    if (i < 0) continue;
    AnimSampler rot{Interpolation::Linear, times, {}, 4};
    rot.values.reserve(frames * 4);
    glm::quat prev = keys[0][n].rotation;
    for (int f = 0; f < frames; ++f) {
      glm::quat q = keys[f][n].rotation;
      if (glm::dot(q, prev) < 0) q = -q;  // the short way between keys
      prev = q;
      rot.values.insert(rot.values.end(), {q.x, q.y, q.z, q.w});
    }
    clip.channels.push_back({n, AnimPath::Rotation, static_cast<int>(clip.samplers.size())});
    clip.samplers.push_back(std::move(rot));
    if (i == hipsEntry || driven[i].parentEntry >= 0) {
      AnimSampler tr{Interpolation::Linear, times, {}, 3};
      tr.values.reserve(frames * 3);
      for (int f = 0; f < frames; ++f) {
        const glm::vec3 v = keys[f][n].translation;
        tr.values.insert(tr.values.end(), {v.x, v.y, v.z});
      }
      clip.channels.push_back({n, AnimPath::Translation, static_cast<int>(clip.samplers.size())});
      clip.samplers.push_back(std::move(tr));
    }
  }
  if (hipsEntry < 0) note("no hips mapped: no root motion");

  // The report: bone directions, and the feet while the source's are planted.
  RetargetReport& report = result.report;
  double limbSum = 0, limbMax = 0;
  long limbCount = 0;
  for (const Driven& d : driven) {
    if (d.sDir < 0) continue;
    JointDirectionError e{d.bone, source.nodes[d.s].name, target.nodes[d.t].name, 0, 0};
    double sum = 0;
    for (int f = 0; f < frames; ++f) {
      const glm::dvec3 ds = glm::dvec3(G * (positionOf(sAt(f, d.sDir)) - positionOf(sAt(f, d.s))));
      const glm::dvec3 dt = glm::dvec3(positionOf(tWorld[f][d.tDir]) - positionOf(tWorld[f][d.t]));
      const double c = glm::dot(ds, dt) / std::max(glm::length(ds) * glm::length(dt), 1e-30);
      const double deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      sum += deg;
      e.maxDeg = std::max(e.maxDeg, deg);
    }
    e.meanDeg = sum / frames;
    if (isLimbBone(d.bone)) limbSum += sum, limbCount += frames, limbMax = std::max(limbMax, e.maxDeg);
    report.joints.push_back(e);
  }
  report.limbMeanDeg = limbCount ? limbSum / limbCount : kNaN;
  report.limbMaxDeg = limbCount ? limbMax : kNaN;
  double skate = 0, sourceSpeed = 0;
  report.plantedFrames = 0;
  for (const char* side : {"left", "right"}) {
    int e = entryOf(side + std::string("Foot"));
    if (e < 0) e = entryOf(side + std::string("Toes"));
    if (e < 0 || frames < 3 || !(sLeg > 0)) continue;
    double low = 1e30;
    for (int f = 0; f < frames; ++f) low = std::min(low, double(glm::dot(positionOf(sAt(f, driven[e].s)), sf.up)));
    for (int f = 1; f + 1 < frames; ++f) {
      const double vs = glm::length(positionOf(sAt(f + 1, driven[e].s)) - positionOf(sAt(f - 1, driven[e].s))) * fps / 2;
      const double h = glm::dot(positionOf(sAt(f, driven[e].s)), sf.up) - low;
      if (vs > RetargetReport::kPlantedSpeed * sLeg || h > RetargetReport::kPlantedHeight * sLeg) continue;
      const double vt = glm::length(positionOf(tWorld[f + 1][driven[e].t]) - positionOf(tWorld[f - 1][driven[e].t])) * fps / 2;
      skate += vt / tLeg;
      sourceSpeed += vs / sLeg;
      ++report.plantedFrames;
    }
  }
  report.footSkating = report.plantedFrames ? skate / report.plantedFrames : kNaN;
  report.sourceFootSpeed = report.plantedFrames ? sourceSpeed / report.plantedFrames : kNaN;
  note(std::to_string(frames) + " frames at " + formatG9(fps) + " fps, " + std::to_string(driven.size()) + " joints driven");
  return result;
}

std::string formatReport(const RetargetReport& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-22s %-26s %9s %9s\n", "bone", "source", "target", "mean deg", "max deg");
  out += line;
  for (const JointDirectionError& e : r.joints) {
    std::snprintf(line, sizeof line, "%-16s %-22s %-26s %9.2f %9.2f\n", e.bone.empty() ? "(custom)" : e.bone.c_str(),
                  e.source.c_str(), e.target.c_str(), e.meanDeg, e.maxDeg);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "frames: %d at %g fps, root motion scale %g; planted foot frames %d, the source's own foot speed "
                "there %.4f leg lengths per second\n",
                r.frames, r.fps, r.scale, r.plantedFrames, r.sourceFootSpeed);
  out += line;
  std::snprintf(line, sizeof line, "limb direction error: mean %.2f deg, max %.2f deg\n", r.limbMeanDeg, r.limbMaxDeg);
  out += line;
  std::snprintf(line, sizeof line, "foot skating: %.4f leg lengths per second\n", r.footSkating);
  out += line;
  return out;
}

}  // namespace skin
