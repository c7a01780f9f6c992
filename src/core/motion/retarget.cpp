#include "core/motion/retarget.h"

#include <algorithm>
#include <cmath>

#include "core/anim/sample.h"
#include "core/motion/retarget_pairing.h"
#include "core/motion/retarget_report.h"
#include "core/rig/pose.h"
#include "core/util/text.h"

namespace skin {
namespace {

using namespace retargeting;

// More output keys than this (frames x driven joints) is no motion a rig can hold.
constexpr double kMaxKeys = 5e7;

// The source's frame rate: the median key interval (a BVH keys every frame).
double frameRateOf(const Animation& motion) {
  std::vector<float> dts;
  for (const AnimSampler& s : motion.samplers)
    for (size_t k = 1; k < s.times.size(); ++k) dts.push_back(s.times[k] - s.times[k - 1]);
  if (dts.empty()) return 30;
  std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
  const float dt = dts[dts.size() / 2];
  if (!(dt > 0)) return 30;
  const double fps = std::min(1.0 / dt, 1000.0);
  // Float key times: 1/120 s comes back as 119.99...
  return std::abs(fps - std::round(fps)) < 1e-3 * fps ? std::round(fps) : fps;
}

// LINEAR keys of one channel from per-frame values.
void addChannel(Animation& clip, int node, AnimPath path, const std::vector<float>& times, std::vector<float> values,
                int width) {
  clip.channels.push_back({node, path, static_cast<int>(clip.samplers.size())});
  clip.samplers.push_back({Interpolation::Linear, times, std::move(values), width});
}

}  // namespace

Result<RetargetResult> retarget(const Model& source, const Animation& motion, const Model& target, const JointMap& map,
                                const RetargetOptions& options) {
  const std::string where = "retarget " + (motion.name.empty() ? fileNameOf(source.path) : "'" + motion.name + "'") +
                            " onto " + fileNameOf(target.path);
  if (Status v = validateJointMap(map, source, target, where); !v) return v.error();
  if (options.skin >= static_cast<int>(target.skins.size()))
    return Error{where + ": skin " + std::to_string(options.skin) + ": the target has " +
                 std::to_string(target.skins.size()) + " skins"};
  if (!(options.fps >= 0) || options.fps > 1000)
    return Error{where + ": fps " + formatG9(options.fps) + ": expected 0 (the source's rate) up to 1000"};
  if (!(options.scale >= 0) || !std::isfinite(options.scale))
    return Error{where + ": scale " + formatG9(options.scale) + ": expected a positive number (0 = automatic)"};
  RetargetResult result;
  auto note = [&](std::string s) { result.notes.push_back(std::move(s)); };
  const Pairing pairing = pairSkeletons(source, target, map, options.skin, result.notes);
  const auto& joints = pairing.joints;
  if (joints.empty()) return Error{where + ": no joint is mapped (name them in a map file)"};
  const auto& ws0 = pairing.sourceRest;
  const auto& wt0 = pairing.targetRest;
  const CharacterFrame& sf = pairing.source;
  const CharacterFrame& tf = pairing.target;
  const glm::quat G = pairing.G;

  double scale = 1;
  if (options.scale > 0) {
    scale = options.scale;
    note("root motion scale " + formatG9(scale) + " (given)");
  } else if (pairing.sourceLeg > 0) {
    scale = pairing.targetLeg / pairing.sourceLeg;
    note("root motion scale " + formatG9(scale) + " (target leg " + formatG9(pairing.targetLeg) + " / source leg " +
         formatG9(pairing.sourceLeg) + ")");
  } else {
    note("no legs mapped: root motion scale 1");
  }

  // The output timeline: keys at 0, 1/fps, ... over the motion's duration.
  const double fps = options.fps > 0 ? options.fps : frameRateOf(motion);
  const double duration = std::max(0.0, double(motion.end) - double(motion.start));
  // A hundredth of a frame of slack: CMU writes 1/120 s as .0083333.
  const double frameCount = std::floor(duration * fps + 1e-2) + 1;
  if (frameCount * double(joints.size() + 1) > kMaxKeys)
    return Error{where + ": " + formatG9(frameCount) + " frames at " + formatG9(fps) +
                 " fps is more than a clip can hold; lower the fps"};
  SolvedFrames solved;
  const int frames = solved.frames = static_cast<int>(frameCount);
  solved.fps = fps;

  // The source's world transforms, frame by frame, of the nodes the pairing uses.
  solved.sourceSlot.assign(source.nodes.size(), -1);
  for (const DrivenJoint& d : joints)
    for (int n : {d.s, d.sDir})
      if (n >= 0 && solved.sourceSlot[n] < 0)
        solved.sourceSlot[n] = static_cast<int>(solved.sourceNodes.size()), solved.sourceNodes.push_back(n);
  solved.source.resize(static_cast<size_t>(frames) * solved.sourceNodes.size());
  const Pose sRest = restPose(source);
  Pose pose = sRest;
  for (int f = 0; f < frames; ++f) {
    pose.local = sRest.local;
    const float t = static_cast<float>(std::min(double(motion.start) + f / fps, double(motion.end)));
    applyAnimation(source, motion, t, pose);
    const std::vector<glm::mat4> w = worldTransforms(source, pose);
    for (size_t i = 0; i < solved.sourceNodes.size(); ++i) {
      const glm::mat4& m = w[solved.sourceNodes[i]];
      if (!std::isfinite(m[3][0] + m[3][1] + m[3][2]))
        return Error{where + ": the motion is not finite at " + formatG9(t) + " s (" + source.nodes[solved.sourceNodes[i]].name + ")"};
      solved.source[f * solved.sourceNodes.size() + i] = m;
    }
  }

  // The ground: the lowest the source's feet get, and where the target's stand at rest.
  double sGround = 0, tGround = 0;
  if (!pairing.feet.empty()) {
    sGround = tGround = 1e30;
    for (int f = 0; f < frames; ++f)
      for (int e : pairing.feet) sGround = std::min(sGround, double(glm::dot(positionOf(solved.sourceAt(f, joints[e].s)), sf.up)));
    for (int e : pairing.feet) tGround = std::min(tGround, double(glm::dot(positionOf(wt0[joints[e].t]), tf.up)));
  } else if (pairing.hips >= 0) {
    note("no feet mapped: the hips keep their rest height offset from the source's");
    sGround = glm::dot(positionOf(ws0[joints[pairing.hips].s]), sf.up);
    tGround = glm::dot(positionOf(wt0[joints[pairing.hips].t]), tf.up);
  }

  // Solve the target frame by frame, parents first; joints moved with a humanoid parent that is
  // not their parent (and what hangs below them) after everything else.
  std::vector<int> jointAt(target.nodes.size(), -1);
  for (size_t i = 0; i < joints.size(); ++i) jointAt[joints[i].t] = static_cast<int>(i);
  std::vector<char> late(target.nodes.size(), 0);
  for (int n : target.nodeOrder) {
    const int p = target.nodes[n].parent;
    late[n] = (jointAt[n] >= 0 && joints[jointAt[n]].attachedTo >= 0) || (p >= 0 && late[p]);
  }
  for (const DrivenJoint& d : joints)
    if (d.attachedTo >= 0)
      note("'" + target.nodes[d.t].name + "' is not below '" + target.nodes[joints[d.attachedTo].t].name +
           "' in the target: moved with it");
  const Pose tRest = restPose(target);
  std::vector<std::vector<Trs>> keys(frames);
  solved.target.resize(frames);
  const glm::vec3 tHipsRest = pairing.hips >= 0 ? positionOf(wt0[joints[pairing.hips].t]) : glm::vec3(0);
  const glm::vec3 sHipsRest = pairing.hips >= 0 ? positionOf(ws0[joints[pairing.hips].s]) : glm::vec3(0);
  auto solveFrames = [&](double lift) {
    for (int f = 0; f < frames; ++f) {
      std::vector<Trs> local = tRest.local;
      std::vector<glm::mat4>& w = solved.target[f];
      w.assign(target.nodes.size(), glm::mat4(1));
      auto solve = [&](int n) {
        const int p = target.nodes[n].parent;
        const glm::mat4 parent = p >= 0 ? w[p] : glm::mat4(1);
        const int i = jointAt[n];
        if (i < 0) {  // unmapped: its rest transform (the file's exact matrix where it had one)
          w[n] = parent * (target.nodes[n].hadMatrix ? target.nodes[n].restMatrix : toMatrix(local[n]));
          return;
        }
        const DrivenJoint& d = joints[i];
        local[n].rotation = safeNormalize(glm::inverse(rotationOf(parent)) * G * rotationOf(solved.sourceAt(f, d.s)) * d.afterSource);
        bool placed = false;
        glm::vec3 at(0);
        if (i == pairing.hips) {
          // Horizontally the source's displacement from its rest place; vertically its height over
          // its ground; both scaled, in the target's frame.
          const glm::vec3 ps = positionOf(solved.sourceAt(f, d.s));
          glm::vec3 moved = ps - sHipsRest;
          moved -= glm::dot(moved, sf.up) * sf.up;
          const float height = static_cast<float>(tGround + lift + scale * (glm::dot(ps, sf.up) - sGround));
          at = tHipsRest - glm::dot(tHipsRest, tf.up) * tf.up + static_cast<float>(scale) * (G * moved) + height * tf.up;
          placed = true;
        } else if (d.attachedTo >= 0) {
          const int pt = joints[d.attachedTo].t;
          at = glm::vec3(w[pt] * glm::inverse(wt0[pt]) * glm::vec4(positionOf(wt0[n]), 1));
          placed = true;
        }
        if (placed) local[n].translation = glm::vec3(glm::inverse(parent) * glm::vec4(at, 1));
        w[n] = parent * toMatrix(local[n]);
      };
      for (int n : target.nodeOrder)
        if (!late[n]) solve(n);
      for (int n : target.nodeOrder)
        if (late[n]) solve(n);
      keys[f] = std::move(local);
    }
  };
  // The hips' height follows the source's over its ground, scaled; then the whole clip is lifted
  // so that the lowest the target's feet get is where they stand at rest, as the source's lowest
  // is its ground (proportions differ: Godette's thighs start lower under her hips than CMU's).
  solveFrames(0);
  if (!pairing.feet.empty() && pairing.hips >= 0) {
    double low = 1e30;
    for (int f = 0; f < frames; ++f)
      for (int e : pairing.feet) low = std::min(low, double(glm::dot(positionOf(solved.target[f][joints[e].t]), tf.up)));
    if (std::abs(tGround - low) > 0) solveFrames(tGround - low);
    note("feet on the ground: the hips " + std::string(tGround > low ? "raised" : "lowered") + " by " +
         formatG9(std::abs(tGround - low)) + " from the scaled source height");
  }

  // The clip: a rotation channel per driven joint, translations for the hips and moved joints.
  Animation& clip = result.clip;
  clip.name = motion.name.empty() ? "retargeted" : motion.name;
  clip.fileIndex = -1;
  clip.edited = true;
  clip.start = 0;
  clip.end = static_cast<float>((frames - 1) / fps);
  std::vector<float> times(frames);
  for (int f = 0; f < frames; ++f) times[f] = static_cast<float>(f / fps);
  for (int n : target.nodeOrder) {
    const int i = jointAt[n];
    if (i < 0) continue;
    std::vector<float> values;
    values.reserve(static_cast<size_t>(frames) * 4);
    glm::quat prev = keys[0][n].rotation;
    for (int f = 0; f < frames; ++f) {
      glm::quat q = keys[f][n].rotation;
      if (glm::dot(q, prev) < 0) q = -q;  // the short way between keys
      prev = q;
      values.insert(values.end(), {q.x, q.y, q.z, q.w});
    }
    addChannel(clip, n, AnimPath::Rotation, times, std::move(values), 4);
    if (i == pairing.hips || joints[i].attachedTo >= 0) {
      values.clear();
      for (int f = 0; f < frames; ++f) values.insert(values.end(), {keys[f][n].translation.x, keys[f][n].translation.y, keys[f][n].translation.z});
      addChannel(clip, n, AnimPath::Translation, times, std::move(values), 3);
    }
  }
  if (pairing.hips < 0) note("no hips mapped: no root motion");

  result.report.fps = fps;
  result.report.frames = frames;
  result.report.scale = scale;
  measureReport(source, target, pairing, solved, result.report);
  note(std::to_string(frames) + " frames at " + formatG9(fps) + " fps, " + std::to_string(joints.size()) + " joints driven");
  return result;
}

}  // namespace skin
