#include "core/rig/two_bone_ik.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace skin {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float wrapAngle(float a) { return std::remainder(a, 2 * kPi); }  // into [-pi, pi]

// A unit vector perpendicular to `v` (unit), the same one every time for the same `v`.
glm::vec3 anyPerpendicular(const glm::vec3& v) {
  const glm::vec3 a = std::abs(v.x) < 0.6f ? glm::vec3(1, 0, 0) : std::abs(v.y) < 0.6f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  return glm::normalize(glm::cross(v, a));
}

// The smallest rotation taking unit `from` to unit `to`; a half turn about a perpendicular axis
// when they are opposite.
glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 axis = glm::cross(from, to);
  const float s = glm::length(axis), c = glm::dot(from, to);
  if (s < 1e-7f) return c > 0 ? glm::quat(1, 0, 0, 0) : glm::angleAxis(kPi, anyPerpendicular(from));
  return glm::angleAxis(std::atan2(s, c), axis / s);
}

// The part of `v` perpendicular to unit `axis`.
glm::vec3 across(const glm::vec3& v, const glm::vec3& axis) { return v - glm::dot(v, axis) * axis; }

struct Chain {
  int root, middle, effector;
};

// The bend: the middle joint turned by `phi` about unit axis `h` moves the lower bone `l` (middle
// to effector) and leaves the upper bone `u` (root to middle), both in the root's frame; `g` maps
// that frame to lengths as the target's distance measures them (the root's own scale). The
// root-effector distance is |g (u + R(phi) l)| = |K + cos(phi) Q + sin(phi) W|. When g keeps angles
// (a uniform scale), |Q| = |W| and Q.W = 0: the square is a sinusoid, k + 2 (A cos phi + B sin phi),
// which the law of cosines solves (for h perpendicular to both bones, A cos phi + B sin phi is
// |u||l| cos of the angle between them: the textbook form). A non-uniform scale makes it a
// trigonometric polynomial of degree 2, whose turns are found numerically.
struct Bend {
  glm::vec3 K, Q, W;
  bool sinusoid;
  Bend(const glm::vec3& u, const glm::vec3& l, const glm::vec3& h, const glm::vec3& g) {
    const glm::vec3 lAlong = glm::dot(l, h) * h, lAcross = l - lAlong;
    K = g * (u + lAlong);
    Q = g * lAcross;
    W = g * glm::cross(h, lAcross);
    const float q = glm::length(Q), w = glm::length(W);
    sinusoid = std::abs(q - w) <= 1e-6f * std::max(q, w) && std::abs(glm::dot(Q, W)) <= 1e-6f * q * w;
  }
  float distance(float phi) const { return glm::length(K + std::cos(phi) * Q + std::sin(phi) * W); }

  // Turns worth trying for distance `d`: those that give it, and the nearest and farthest the
  // bend can reach (what is left when no turn gives it, or the hinge range excludes those that do).
  std::vector<float> turnsFor(float d) const {
    if (sinusoid) {
      const float A = glm::dot(K, Q), B = glm::dot(K, W), r = std::sqrt(A * A + B * B);
      if (r < 1e-12f) return {0.0f};  // the bend cannot change the distance: the axis lies along the upper bone
      const float k = glm::dot(K, K) + glm::dot(Q, Q);
      const float base = std::atan2(B, A), off = std::acos(glm::clamp((d * d - k) / (2 * r), -1.0f, 1.0f));
      return {base + off, base - off, base, base + kPi};
    }
    // The distance's extrema (nearest and farthest reach) first, by golden-section search around
    // each sampled one; between two neighbouring extrema it is monotonic, so each piece holds at
    // most one turn that gives d, found by bisection (sign changes between samples would miss two
    // turns close to an extremum, where a target near full reach puts them).
    constexpr int kSamples = 90;
    auto phiAt = [](int i) { return -kPi + 2 * kPi * static_cast<float>(i) / kSamples; };
    std::vector<float> out;
    for (int i = 0; i < kSamples; ++i) {
      const float prev = distance(phiAt(i - 1)), here = distance(phiAt(i)), next = distance(phiAt(i + 1));
      const float sign = here > prev && here >= next ? 1.0f : here < prev && here <= next ? -1.0f : 0.0f;
      if (sign == 0) continue;
      float a = phiAt(i - 1), b = phiAt(i + 1);
      for (int it = 0; it < 40; ++it) {
        const float x1 = b - 0.618034f * (b - a), x2 = a + 0.618034f * (b - a);
        if (sign * distance(x1) > sign * distance(x2)) b = x2; else a = x1;
      }
      out.push_back(0.5f * (a + b));
    }
    if (out.empty()) return {0.0f};  // the bend does not change the distance
    const size_t extrema = out.size();
    auto error = [&](float phi) { return distance(phi) - d; };
    for (size_t i = 0; i < extrema; ++i) {
      float lo = out[i], hi = i + 1 < extrema ? out[i + 1] : out[0] + 2 * kPi;
      float elo = error(lo);
      if ((elo <= 0) == (error(hi) <= 0)) continue;
      for (int it = 0; it < 40; ++it) {
        const float mid = 0.5f * (lo + hi), emid = error(mid);
        if ((emid <= 0) == (elo <= 0)) lo = mid, elo = emid; else hi = mid;
      }
      out.push_back(0.5f * (lo + hi));
    }
    return out;
  }
};

struct MiddleTurn {
  float phi = 0;          // about the bend axis, from where the middle joint is now
  bool atLimit = false;   // an end of the hinge range, chosen because the target needs more
  bool reachable = true;  // some allowed turn gives the distance
};

// The turn of the middle joint that makes the root-effector distance `d`: of the turns that do,
// the one nearest the current pose (the limb does not flip its bend); with a hinge range [lo, hi]
// around the current hinge angle `theta`, only turns within it, else the range's end nearest `d`.
MiddleTurn chooseTurn(const Bend& bend, float d, const std::optional<std::pair<float, float>>& range, float theta,
                      float tolerance) {
  std::vector<float> candidates = bend.turnsFor(d);
  const size_t free = candidates.size();
  if (range) {
    candidates.push_back(range->first - theta);
    candidates.push_back(range->second - theta);
  }
  auto allowed = [&](float phi) {
    if (!range) return true;
    const float t = wrapAngle(theta + phi);
    return t >= range->first - 1e-6f && t <= range->second + 1e-6f;
  };
  MiddleTurn best;
  float bestError = INFINITY, bestMove = INFINITY, freeError = INFINITY;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const float phi = wrapAngle(candidates[i]), error = std::abs(bend.distance(phi) - d);
    if (i < free) freeError = std::min(freeError, error);
    if (!allowed(phi)) continue;
    const bool better = error < bestError - tolerance || (error <= bestError + tolerance && std::abs(phi) < bestMove);
    if (better) {
      best.phi = phi;
      best.atLimit = i >= free;
      bestError = error, bestMove = std::abs(phi);
    }
  }
  best.reachable = bestError <= tolerance;
  // At an end of the range because the target needed more than the range, not merely there.
  best.atLimit = best.atLimit && bestError > freeError + tolerance;
  return best;
}

struct Outcome {
  float distance;
  bool reachable, limitedByHinge;
};

void setAndUpdate(const Model& model, Pose& pose, std::vector<glm::mat4>& world, int node, const glm::quat& q) {
  setRotation(pose, node, q);
  updateSubtree(model, pose, node, world);
}

// The solve. Each joint's turn is worked out in the frame its local rotation turns in, so that it
// is exact whatever scale (non-uniform, even sheared) the ancestors carry: a joint's local matrix
// T R S maps its subtree into its parent's frame, so turning R to q R turns the subtree by exactly q
// there. The middle joint turns in the root's frame `m`, the root in its parent's frame `p`, and
// between the two lies the root's own R S: lengths in p are those of S times a vector of m.
Outcome solve(const Model& model, Pose& pose, std::vector<glm::mat4>& world, const Chain& ch, const glm::vec3& target,
           const TwoBoneOptions& opt, const JointLimit* limit, const glm::mat3& pFromWorld) {
  auto at = [&](int n) { return glm::vec3(world[n][3]); };
  const glm::vec3 a = at(ch.root), b = at(ch.middle), c = at(ch.effector);
  const glm::mat3 mFromWorld = glm::inverse(glm::mat3(world[ch.root]));
  const glm::vec3 um = mFromWorld * (b - a), lm = mFromWorld * (c - b);
  const glm::vec3 rootScale = pose.local[ch.root].scale;
  const glm::vec3 tp = pFromWorld * (target - a);
  const float dp = glm::length(tp), chainP = glm::length(rootScale * um) + glm::length(rootScale * lm);
  const float tolerance = 1e-6f * chainP;
  Outcome out{0, true, false};

  // 1. The middle joint's bend, about its hinge or about the limb's current bend axis.
  const glm::quat& restM = model.nodes[ch.middle].rest.rotation;
  const glm::quat localM = pose.local[ch.middle].rotation;
  if (limit && limit->kind == LimitKind::Hinge) {
    // The joint is on its hinge (solveTwoBone clamped it): local = rest * angleAxis(theta, axis),
    // which turns `axis` to rest * axis in frame m whatever theta is.
    const float theta = twistAngle(glm::inverse(restM) * localM, limit->axis);
    const Bend bend(um, lm, glm::normalize(restM * limit->axis), rootScale);
    const MiddleTurn turn = chooseTurn(bend, dp, std::make_pair(limit->minAngle, limit->maxAngle), theta, tolerance);
    // Set from the hinge angle itself, so that the joint stays exactly on its hinge.
    const float next = glm::clamp(wrapAngle(theta + turn.phi), limit->minAngle, limit->maxAngle);
    setAndUpdate(model, pose, world, ch.middle, restM * glm::angleAxis(next, limit->axis));
    out.reachable = turn.reachable;
    out.limitedByHinge = turn.atLimit;
  } else {
    glm::vec3 h = glm::cross(um, lm);
    if (glm::length(h) < 1e-6f * glm::length(um) * glm::length(lm)) {
      // A straight limb has no bend axis yet: bend toward the pole (the root's twist finishes the
      // job either way), else any way.
      const glm::vec3 un = glm::normalize(um);
      const glm::vec3 towardPole = opt.pole ? across(mFromWorld * (*opt.pole - a), un) : glm::vec3(0);
      h = glm::length(towardPole) > 1e-6f * glm::length(um) ? glm::cross(un, towardPole) : anyPerpendicular(un);
    }
    h = glm::normalize(h);
    const MiddleTurn turn = chooseTurn(Bend(um, lm, h, rootScale), dp, std::nullopt, 0, tolerance);
    glm::quat next = glm::angleAxis(turn.phi, h) * localM;
    if (limit) next = clampToLimit(*limit, restM, next);  // a cone: inside, even if the limb then falls short
    if (next != localM) setAndUpdate(model, pose, world, ch.middle, next);
    out.reachable = turn.reachable;
  }

  // 2. The root aims the effector at the target, then twists the limb about that line to the pole.
  // A ray from the root and a half-plane along it are the same in every frame, so aiming and the
  // pole's side are decided in frame p without loss.
  const glm::vec3 aimed = pFromWorld * (at(ch.effector) - a);
  if (glm::length(aimed) > 1e-7f * chainP && dp > 1e-7f * chainP) {
    const glm::vec3 dir = tp / dp;
    glm::quat delta = rotationBetween(glm::normalize(aimed), dir);
    if (opt.pole) {
      const glm::vec3 middleAcross = across(delta * (pFromWorld * (b - a)), dir);
      const glm::vec3 poleAcross = across(pFromWorld * (*opt.pole - a), dir);
      if (glm::length(middleAcross) > 1e-6f * chainP && glm::length(poleAcross) > 1e-6f * chainP) {
        const float twist = std::atan2(glm::dot(glm::cross(middleAcross, poleAcross), dir), glm::dot(middleAcross, poleAcross));
        delta = glm::angleAxis(twist, dir) * delta;
      }
    }
    setAndUpdate(model, pose, world, ch.root, delta * pose.local[ch.root].rotation);
  }
  out.distance = glm::length(at(ch.effector) - target);
  return out;
}

}  // namespace

Result<TwoBoneResult> solveTwoBone(const Model& model, Pose& pose, int effector, const glm::vec3& target,
                                   const TwoBoneOptions& opt) {
  const int nodes = static_cast<int>(model.nodes.size());
  if (effector < 0 || effector >= nodes) return Error{"two-bone IK: node " + std::to_string(effector) + " does not exist"};
  const int middle = model.nodes[effector].parent, root = middle >= 0 ? model.nodes[middle].parent : -1;
  if (root < 0)
    return Error{"two-bone IK: " + model.nodes[effector].name + " (node " + std::to_string(effector) +
                 ") has no grandparent: no two-bone chain ends there"};
  const Chain ch{root, middle, effector};
  const std::string chainName = (model.nodes[effector].name.empty() ? "" : model.nodes[effector].name + " ") + "(node " +
                                std::to_string(effector) + ")";
  std::vector<glm::mat4> world = worldTransforms(model, pose);
  auto at = [&](int n) { return glm::vec3(world[n][3]); };
  const float upper = glm::length(at(middle) - at(root)), lower = glm::length(at(effector) - at(middle));
  if (!(upper > 0) || !(lower > 0) || !std::isfinite(upper + lower))
    return Error{"two-bone IK: a bone of the chain ending at " + chainName + " has zero length"};
  const int above = model.nodes[root].parent;
  const glm::mat3 parentLinear = above >= 0 ? glm::mat3(world[above]) : glm::mat3(1.0f);
  // The frames the turns are worked out in (see solve) must be invertible.
  auto invertible = [](const glm::mat3& m) {
    const float det = glm::determinant(m);
    return det != 0 && std::isfinite(det) && std::isfinite(1 / det);
  };
  if (!invertible(parentLinear) || !invertible(glm::mat3(world[root])))
    return Error{"two-bone IK: the chain ending at " + chainName + " sits under a zero scale"};
  TwoBoneResult r;
  r.root = root;
  r.middle = middle;
  const JointLimit* limit = opt.limits ? opt.limits->find(middle) : nullptr;
  // A middle joint outside its limit comes inside first: the solve measures the hinge from there.
  if (limit) {
    const glm::quat q = clampToLimit(*limit, model.nodes[middle].rest.rotation, pose.local[middle].rotation);
    if (q != pose.local[middle].rotation) {
      setRotation(pose, middle, q);
      updateSubtree(model, pose, middle, world);
    }
  }
  const Outcome p = solve(model, pose, world, ch, target, opt, limit, glm::inverse(parentLinear));
  r.distance = p.distance;
  r.reachable = p.reachable;
  r.limitedByHinge = p.limitedByHinge;
  return r;
}

}  // namespace skin
