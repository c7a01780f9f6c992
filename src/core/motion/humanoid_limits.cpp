#include "core/motion/humanoid_limits.h"

#include "core/motion/humanoid.h"
#include "core/rig/pose.h"

namespace skin {
namespace {

glm::vec3 at(const std::vector<glm::mat4>& world, int n) { return glm::vec3(world[n][3]); }

// The facing input from the matched bones: the legs' pair, else the arms', else the shoulders'.
FacingInput facingInput(const Model& model, const HumanoidMatch& match, const std::vector<glm::mat4>& world) {
  FacingInput in;
  in.vrm = model.avatar.version;
  for (const char* part : {"UpperLeg", "UpperArm", "Shoulder"}) {
    const int l = match.nodeOf(std::string("left") + part), r = match.nodeOf(std::string("right") + part);
    if (l < 0 || r < 0 || glm::length(at(world, l) - at(world, r)) == 0) continue;
    in.left = at(world, l);
    in.right = at(world, r);
    break;
  }
  return in;
}

// Where the bone of `joint` ends when the rig names no next bone (RobotExpressive's forearms end
// in palms and a thumb, its "Hand.L" is a mesh): the centre of the child joints, away from it.
std::optional<glm::vec3> childrenCentre(const Model& model, const std::vector<glm::mat4>& world, int joint) {
  glm::vec3 sum(0);
  int count = 0;
  for (int c : model.nodes[joint].children) {
    bool isJoint = false;
    for (const Skin& s : model.skins) isJoint = isJoint || skinSlotOf(s, c) >= 0;
    if (isJoint && glm::length(at(world, c) - at(world, joint)) > 0) sum += at(world, c), ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / static_cast<float>(count);
}

bool isAncestor(const Model& model, int a, int b) {
  for (int p = model.nodes[b].parent; p >= 0; p = model.nodes[p].parent)
    if (p == a) return true;
  return false;
}

int depthOf(const Model& model, int n) {
  int d = 0;
  for (int p = model.nodes[n].parent; p >= 0; p = model.nodes[p].parent) ++d;
  return d;
}

struct Limb {
  int upper = -1, middle = -1, end = -1;
  bool byNames = false;
};

// The limb upper -> middle -> end: matchHumanoid's bones, or, when it placed no middle bone (the
// limb hangs off a chain other than the hips': rigify's DEF arms under ORG-chest in Lumberjack),
// the joints whose names say so, each below the one before (the end may be missing), the best
// named and then the shallowest.
Limb findLimb(const Model& model, int skin, const HumanoidMatch& match, const std::string& upperBone,
              const std::string& middleBone, const std::string& endBone) {
  Limb limb{match.nodeOf(upperBone), match.nodeOf(middleBone), match.nodeOf(endBone), false};
  if (limb.middle >= 0) return limb;
  std::vector<char> eligible(model.nodes.size(), model.skins.empty() ? 1 : 0);
  for (size_t s = 0; s < model.skins.size(); ++s)
    if (skin < 0 || static_cast<int>(s) == skin)
      for (int j : model.skins[s].joints)
        if (j >= 0 && j < static_cast<int>(model.nodes.size())) eligible[j] = 1;
  struct Named {
    int node;
    float confidence;
  };
  auto named = [&](const std::string& bone, int matched) {
    std::vector<Named> out;
    if (matched >= 0) return std::vector<Named>{{matched, 1.0f}};
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (eligible[n])
        for (const NameCandidate& c : boneCandidates(model.nodes[n].name))
          if (c.bone == bone) out.push_back({static_cast<int>(n), c.confidence});
    return out;
  };
  const auto uppers = named(upperBone, limb.upper), middles = named(middleBone, -1), ends = named(endBone, limb.end);
  float best = 0;
  int bestDepth = 0;
  for (const Named& m : middles)
    for (const Named& u : uppers) {
      if (!isAncestor(model, u.node, m.node)) continue;
      Named e{-1, 0};
      for (const Named& x : ends)
        if (isAncestor(model, m.node, x.node) && x.confidence > e.confidence) e = x;
      const float score = u.confidence + m.confidence + e.confidence;
      const int depth = depthOf(model, m.node);
      if (score > best + 1e-6f || (score > best - 1e-6f && depth < bestDepth)) {
        best = score, bestDepth = depth;
        limb = {u.node, m.node, e.node, true};
      }
    }
  return limb;
}

}  // namespace

HumanoidLimits inferHumanoidLimits(const Model& model, int skin, const HumanoidLimitOptions& opt) {
  HumanoidLimits out;
  const HumanoidMatch match = matchHumanoid(model, skin);
  const std::vector<glm::mat4> world = worldTransforms(model, restPose(model));
  out.facing = facingOf(facingInput(model, match, world));
  const glm::vec3 front = out.facing.front;
  auto node = [&](const std::string& bone) { return match.nodeOf(bone); };

  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    auto hinge = [&](const std::string& upperBone, const std::string& bone, const std::string& endBone,
                     const glm::vec3& flexToward, float flexion) {
      const Limb limb = findLimb(model, skin, match, upperBone, bone, endBone);
      if (limb.middle < 0) return;
      const std::optional<glm::vec3> endAt =
          limb.end >= 0 ? std::optional(at(world, limb.end)) : childrenCentre(model, world, limb.middle);
      if (limb.upper < 0 || !endAt) {
        out.skipped.push_back(bone + ": no " + (limb.upper < 0 ? upperBone : endBone) + " to take the limb's line from");
        return;
      }
      const auto h =
          inferLimbHinge(model, world, limb.middle, at(world, limb.upper), *endAt, flexToward, {flexion, opt.hyperExtension});
      if (!h) {
        out.skipped.push_back(bone + ": the limb has no length or points the way it flexes");
        return;
      }
      out.limits.set(limb.middle, h->limit);
      out.joints.push_back({bone, limb.middle, h->limit, true, h->from, h->worldAxis, h->restFlexion, *endAt, limb.byNames});
    };
    auto cone = [&](const std::string& bone, const Limb& limb, int joint, int from, int to, float swing, float twist) {
      if (joint < 0) return;
      if (from < 0 || to < 0) {
        out.skipped.push_back(bone + ": no bone beyond it to take its direction from");
        return;
      }
      const glm::vec3 direction = at(world, to) - at(world, from);
      const auto c = inferConeLimit(model, world, joint, direction, swing, twist);
      if (!c) {
        out.skipped.push_back(bone + ": the bone has no length");
        return;
      }
      out.limits.set(joint, *c);
      out.joints.push_back({bone, joint, *c, false, HingeAxisFrom::Facing, glm::normalize(direction), 0, glm::vec3(0), limb.byNames});
    };
    hinge(s + "UpperLeg", s + "LowerLeg", s + "Foot", -front, opt.kneeFlexion);  // the shin flexes backward
    hinge(s + "UpperArm", s + "LowerArm", s + "Hand", front, opt.elbowFlexion);   // the forearm forward
    if (!opt.cones) continue;
    const Limb leg = findLimb(model, skin, match, s + "UpperLeg", s + "LowerLeg", s + "Foot");
    const Limb arm = findLimb(model, skin, match, s + "UpperArm", s + "LowerArm", s + "Hand");
    cone(s + "UpperLeg", leg, leg.upper, leg.upper, leg.middle, opt.hipSwing, opt.hipTwist);
    cone(s + "UpperArm", arm, arm.upper, arm.upper, arm.middle, opt.shoulderSwing, opt.shoulderTwist);
    // A wrist twists about the forearm's line (pronation), whatever way its fingers point.
    cone(s + "Hand", arm, arm.end, arm.middle, arm.end, opt.wristSwing, opt.wristTwist);
  }
  return out;
}

}  // namespace skin
