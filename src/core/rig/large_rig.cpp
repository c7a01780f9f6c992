#include "core/rig/large_rig.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/rig/pose.h"

namespace skin {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// ---- The skeleton: joints with world positions (rest rotations are identity) ----

struct JointSpec {
  std::string name;
  int parent = -1;
  glm::vec3 position{0.0f};
  glm::vec3 boneEnd{0.0f};  // where the joint's bone ends (its chain child, or a tip)
};

struct Skeleton {
  std::vector<JointSpec> joints;
  int add(const std::string& name, int parent, glm::vec3 position) {
    joints.push_back({name, parent, position, position});
    return static_cast<int>(joints.size()) - 1;
  }
  const glm::vec3& at(int j) const { return joints[j].position; }
  void bone(int j, glm::vec3 end) { joints[j].boneEnd = end; }
};

// ---- Body parts: tubes along a polyline of stations, domed at both ends ----

struct Station {
  glm::vec3 point;
  float r1, r2;  // radii along the ring's first and second normal
};

struct Part {
  std::vector<Station> path;
  glm::vec3 reference;   // the ring's first normal is this, made perpendicular to the tangent
  float capStart, capEnd;  // how far each dome reaches beyond the end station
  std::vector<int> bones;  // the joints whose bones may weigh the part's vertices
};

struct Character {
  Skeleton skeleton;
  std::vector<Part> parts;
  int hips = -1, spine1 = -1, chest = -1, neck = -1;
  int upperArm[2], forearm[2], upLeg[2], leg[2];
};

Character buildCharacter() {
  Character c;
  Skeleton& s = c.skeleton;
  const int root = s.add("Root", -1, {0, 0, 0});
  const int hips = s.add("Hips", root, {0, 1.00f, 0});
  const int spine = s.add("Spine", hips, {0, 1.10f, 0});
  const int spine1 = s.add("Spine1", spine, {0, 1.22f, 0});
  const int spine2 = s.add("Spine2", spine1, {0, 1.34f, 0});
  const int chest = s.add("Chest", spine2, {0, 1.45f, 0});
  const int neck = s.add("Neck", chest, {0, 1.55f, 0});
  const int neck1 = s.add("Neck1", neck, {0, 1.60f, 0});
  const int head = s.add("Head", neck1, {0, 1.66f, 0});
  const int headEnd = s.add("HeadEnd", head, {0, LargeRigShape::kHeight, 0});
  for (auto [a, b] : {std::pair{hips, spine}, {spine, spine1}, {spine1, spine2}, {spine2, chest}, {chest, neck},
                      {neck, neck1}, {neck1, head}, {head, headEnd}})
    s.bone(a, s.at(b));
  c.hips = hips, c.spine1 = spine1, c.chest = chest, c.neck = neck;

  // Torso (wider than deep) and the head on its neck.
  c.parts.push_back({{{{0, 0.90f, 0}, 0.15f, 0.11f},
                      {{0, 1.00f, 0}, 0.165f, 0.12f},
                      {{0, 1.15f, 0}, 0.135f, 0.10f},
                      {{0, 1.32f, 0}, 0.165f, 0.11f},
                      {{0, 1.45f, 0}, 0.185f, 0.115f},
                      {{0, 1.53f, 0}, 0.12f, 0.08f}},
                     {1, 0, 0}, 0.08f, 0.05f, {hips, spine, spine1, spine2, chest}});
  c.parts.push_back({{{{0, 1.50f, 0}, 0.055f, 0.055f},
                      {{0, 1.60f, 0}, 0.05f, 0.05f},
                      {{0, 1.66f, 0.01f}, 0.07f, 0.075f},
                      {{0, 1.74f, 0.01f}, 0.095f, 0.105f},
                      {{0, 1.81f, 0}, 0.085f, 0.095f}},
                     {1, 0, 0}, 0.03f, 0.05f, {chest, neck, neck1, head}});

  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 1.0f : -1.0f;  // left is +x for a figure facing +z
    const std::string lr = side == 0 ? "_L" : "_R";
    // Arm: hanging 50 degrees below horizontal (an A pose), the palm towards the thigh.
    const glm::vec3 dir = glm::normalize(glm::vec3(x * std::cos(glm::radians(50.0f)), -std::sin(glm::radians(50.0f)), 0));
    const int clavicle = s.add("Clavicle" + lr, chest, {x * 0.03f, 1.50f, 0});
    const int upperArm = s.add("UpperArm" + lr, clavicle, {x * 0.18f, 1.48f, 0});
    const int forearm = s.add("Forearm" + lr, upperArm, s.at(upperArm) + 0.28f * dir);
    const int hand = s.add("Hand" + lr, forearm, s.at(forearm) + 0.26f * dir);
    for (auto [a, b] : {std::pair{clavicle, upperArm}, {upperArm, forearm}, {forearm, hand}}) s.bone(a, s.at(b));
    c.upperArm[side] = upperArm, c.forearm[side] = forearm;
    c.parts.push_back({{{s.at(upperArm) - 0.07f * dir, 0.05f, 0.05f},
                        {s.at(upperArm), 0.06f, 0.058f},
                        {s.at(upperArm) + 0.14f * dir, 0.05f, 0.048f},
                        {s.at(forearm), 0.042f, 0.04f},
                        {s.at(forearm) + 0.10f * dir, 0.042f, 0.038f},
                        {s.at(hand), 0.03f, 0.022f},
                        {s.at(hand) + 0.04f * dir, 0.045f, 0.018f},
                        {s.at(hand) + 0.08f * dir, 0.043f, 0.016f}},
                       {0, 0, 1}, 0.04f, 0.012f, {chest, clavicle, upperArm, forearm, hand}});
    // Thumb (forward and down) and three fingers, three joints each.
    const glm::vec3 thumbDir = glm::normalize(dir + glm::vec3(0, 0, 0.9f));
    const int thumb1 = s.add("Thumb1" + lr, hand, s.at(hand) + 0.02f * dir + glm::vec3(0, 0, 0.03f));
    const int thumb2 = s.add("Thumb2" + lr, thumb1, s.at(thumb1) + 0.04f * thumbDir);
    const glm::vec3 thumbTip = s.at(thumb2) + 0.035f * thumbDir;
    s.bone(thumb1, s.at(thumb2));
    s.bone(thumb2, thumbTip);
    c.parts.push_back({{{s.at(thumb1) - 0.01f * thumbDir, 0.013f, 0.012f},
                        {s.at(thumb2), 0.011f, 0.01f},
                        {thumbTip, 0.009f, 0.008f}},
                       {0, 1, 0}, 0.005f, 0.009f, {hand, thumb1, thumb2}});
    const char* fingers[] = {"Index", "Middle", "Ring"};
    for (int f = 0; f < 3; ++f) {
      const glm::vec3 knuckle = s.at(hand) + 0.08f * dir + glm::vec3(0, 0, 0.025f * (1 - f));
      const float length = f == 1 ? 1.1f : 1.0f;
      int prev = hand;
      std::array<int, 3> joint{};
      glm::vec3 at = knuckle;
      for (int k = 0; k < 3; ++k) {
        joint[k] = s.add(std::string(fingers[f]) + std::to_string(k + 1) + lr, prev, at);
        at += length * (0.04f - 0.008f * k) * dir;
        prev = joint[k];
      }
      for (int k = 0; k < 3; ++k) s.bone(joint[k], k < 2 ? s.at(joint[k + 1]) : at);
      if (f == 1) s.bone(hand, knuckle);
      c.parts.push_back({{{knuckle - 0.012f * dir, 0.011f, 0.009f},
                          {s.at(joint[1]), 0.0095f, 0.0085f},
                          {s.at(joint[2]), 0.0088f, 0.008f},
                          {at, 0.008f, 0.007f}},
                         {0, 0, 1}, 0.004f, 0.008f, {hand, joint[0], joint[1], joint[2]}});
    }
  }
  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 1.0f : -1.0f;
    const std::string lr = side == 0 ? "_L" : "_R";
    const int upLeg = s.add("UpLeg" + lr, hips, {x * 0.10f, 0.95f, 0});
    const int leg = s.add("Leg" + lr, upLeg, {x * 0.10f, 0.52f, 0.01f});
    const int foot = s.add("Foot" + lr, leg, {x * 0.10f, 0.09f, 0});
    const int toe = s.add("Toe" + lr, foot, {x * 0.10f, 0.03f, 0.13f});
    const int toeEnd = s.add("ToeEnd" + lr, toe, {x * 0.10f, 0.03f, 0.21f});
    for (auto [a, b] : {std::pair{upLeg, leg}, {leg, foot}, {foot, toe}, {toe, toeEnd}}) s.bone(a, s.at(b));
    c.upLeg[side] = upLeg, c.leg[side] = leg;
    c.parts.push_back({{{{x * 0.10f, 1.00f, 0}, 0.085f, 0.085f},
                        {s.at(upLeg), 0.095f, 0.095f},
                        {{x * 0.10f, 0.75f, 0.005f}, 0.08f, 0.08f},
                        {s.at(leg), 0.055f, 0.058f},
                        {{x * 0.10f, 0.38f, 0.0f}, 0.058f, 0.06f},
                        {{x * 0.10f, 0.15f, 0.0f}, 0.04f, 0.04f},
                        {s.at(foot), 0.042f, 0.042f}},
                       {1, 0, 0}, 0.05f, 0.04f, {hips, upLeg, leg, foot}});
    c.parts.push_back({{{{x * 0.10f, 0.05f, -0.05f}, 0.038f, 0.04f},
                        {{x * 0.10f, 0.05f, 0.04f}, 0.045f, 0.042f},
                        {{x * 0.10f, 0.035f, 0.13f}, 0.047f, 0.028f},
                        {{x * 0.10f, 0.03f, 0.19f}, 0.038f, 0.02f}},
                       {1, 0, 0}, 0.03f, 0.025f, {leg, foot, toe}});
  }
  return c;
}

// ---- Sampling a part ----

struct PartGrid {
  int rings = 0;      // body rings (stations along the arc), at least 2
  int segments = 0;   // vertices per ring
  int capStart = 0, capEnd = 0;  // dome rings at each end, the pole not counted
  size_t vertices() const { return size_t(segments) * (rings + capStart + capEnd) + 2; }
};

float pathLength(const Part& p) {
  float l = 0;
  for (size_t i = 1; i < p.path.size(); ++i) l += glm::length(p.path[i].point - p.path[i - 1].point);
  return l;
}

float perimeter(float a, float b) {  // Ramanujan's ellipse perimeter
  return kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

PartGrid gridFor(const Part& p, double density) {
  PartGrid g;
  float widest = 0;
  for (const Station& st : p.path) widest = std::max(widest, perimeter(st.r1, st.r2));
  g.segments = std::max(8, static_cast<int>(std::lround(widest * density)));
  g.rings = std::max(2, static_cast<int>(std::lround(pathLength(p) * density)) + 1);
  auto domeRings = [&](float reach, const Station& end) {
    const float arc = 0.5f * kPi * 0.5f * (reach + 0.5f * (end.r1 + end.r2));
    return std::max(1, static_cast<int>(std::lround(arc * density)));
  };
  g.capStart = domeRings(p.capStart, p.path.front());
  g.capEnd = domeRings(p.capEnd, p.path.back());
  return g;
}

// The centreline point and radii at arc length `s` (radii eased between stations).
Station stationAt(const Part& p, float s) {
  for (size_t i = 1; i < p.path.size(); ++i) {
    const Station &a = p.path[i - 1], &b = p.path[i];
    const float len = glm::length(b.point - a.point);
    if (s <= len || i + 1 == p.path.size()) {
      const float u = std::clamp(len > 0 ? s / len : 0.0f, 0.0f, 1.0f);
      const float e = u * u * (3 - 2 * u);
      return {glm::mix(a.point, b.point, u), a.r1 + (b.r1 - a.r1) * e, a.r2 + (b.r2 - a.r2) * e};
    }
    s -= len;
  }
  return p.path.back();
}

struct Frame {
  glm::vec3 tangent, n1, n2;
};

// The tangent from a central difference a ring radius wide, which rounds the polyline's corners
// so that rings on the inside of a bend do not cross.
Frame frameAt(const Part& p, float s, float length) {
  const Station st = stationAt(p, s);
  const float h = 0.5f * std::max(st.r1, st.r2);
  glm::vec3 t = stationAt(p, std::min(length, s + h)).point - stationAt(p, std::max(0.0f, s - h)).point;
  t = glm::normalize(t);
  glm::vec3 n1 = glm::normalize(p.reference - glm::dot(p.reference, t) * t);
  return {t, n1, glm::cross(t, n1)};
}

struct Surface {
  std::vector<glm::vec3> positions;
  std::vector<float> sigma;     // per vertex: the weights' falloff width (the part's local radius)
  std::vector<uint32_t> part;   // per vertex: which part it belongs to
  std::vector<uint32_t> indices;
};

void emitPart(const Part& p, uint32_t partIndex, const PartGrid& g, Surface& out) {
  const float length = pathLength(p);
  const uint32_t first = static_cast<uint32_t>(out.positions.size());
  auto push = [&](glm::vec3 pos, float sigma) {
    out.positions.push_back(pos);
    out.sigma.push_back(sigma);
    out.part.push_back(partIndex);
  };
  auto ring = [&](glm::vec3 centre, const Frame& f, float r1, float r2, float sigma) {
    for (int k = 0; k < g.segments; ++k) {
      const float a = 2 * kPi * k / g.segments;
      push(centre + r1 * std::cos(a) * f.n1 + r2 * std::sin(a) * f.n2, sigma);
    }
  };
  auto sigmaOf = [](const Station& st) { return 0.7f * 0.5f * (st.r1 + st.r2); };
  // Start pole and dome (from the pole towards the first body ring), body rings, end dome, end pole.
  const Station s0 = stationAt(p, 0), s1 = stationAt(p, length);
  const Frame f0 = frameAt(p, 0, length), f1 = frameAt(p, length, length);
  push(s0.point - p.capStart * f0.tangent, sigmaOf(s0));
  for (int i = 0; i < g.capStart; ++i) {
    const float phi = 0.5f * kPi * (i + 1) / (g.capStart + 1);
    ring(s0.point - p.capStart * std::cos(phi) * f0.tangent, f0, s0.r1 * std::sin(phi), s0.r2 * std::sin(phi), sigmaOf(s0));
  }
  for (int r = 0; r < g.rings; ++r) {
    const float s = length * r / (g.rings - 1);
    const Station st = stationAt(p, s);
    ring(st.point, frameAt(p, s, length), st.r1, st.r2, sigmaOf(st));
  }
  for (int i = g.capEnd - 1; i >= 0; --i) {
    const float phi = 0.5f * kPi * (i + 1) / (g.capEnd + 1);
    ring(s1.point + p.capEnd * std::cos(phi) * f1.tangent, f1, s1.r1 * std::sin(phi), s1.r2 * std::sin(phi), sigmaOf(s1));
  }
  push(s1.point + p.capEnd * f1.tangent, sigmaOf(s1));

  const uint32_t n = static_cast<uint32_t>(g.segments);
  const uint32_t ringCount = static_cast<uint32_t>(g.capStart + g.rings + g.capEnd);
  const uint32_t startPole = first, ring0 = first + 1, endPole = ring0 + ringCount * n;
  for (uint32_t k = 0; k < n; ++k) {  // counter-clockwise seen from outside
    const uint32_t a = ring0 + k, b = ring0 + (k + 1) % n;
    out.indices.insert(out.indices.end(), {startPole, b, a});
  }
  for (uint32_t r = 0; r + 1 < ringCount; ++r)
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t a = ring0 + r * n + k, b = ring0 + r * n + (k + 1) % n;
      const uint32_t c = a + n, d = b + n;
      out.indices.insert(out.indices.end(), {a, b, d, a, d, c});
    }
  const uint32_t last = ring0 + (ringCount - 1) * n;
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t a = last + k, b = last + (k + 1) % n;
    out.indices.insert(out.indices.end(), {endPole, a, b});
  }
}

// The density (vertices per unit length along and around each part) that gives about `target`
// vertices: the count grows with its square, and rounding each part's rings is why a few
// refinements are needed.
double densityFor(const std::vector<Part>& parts, size_t target) {
  auto count = [&](double d) {
    size_t n = 0;
    for (const Part& p : parts) n += gridFor(p, d).vertices();
    return n;
  };
  double d = 100;
  for (int i = 0; i < 8; ++i) d *= std::sqrt(double(target) / double(count(d)));
  return d;
}

float distanceToSegmentSquared(glm::vec3 x, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float u = len2 > 0 ? std::clamp(glm::dot(x - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  const glm::vec3 d = x - (a + u * ab);
  return glm::dot(d, d);
}

// Gaussian in the distance to each of the part's bones, measured from the nearest one, so that
// the falloff along a limb does not depend on how thick it is; the 4 largest, normalised.
void weigh(const Character& c, const Surface& s, Primitive& prim) {
  const size_t n = s.positions.size();
  prim.influences = 4;
  prim.joints.assign(n * 4, 0);
  prim.weights.assign(n * 4, 0.0f);
  for (size_t v = 0; v < n; ++v) {
    const Part& part = c.parts[s.part[v]];
    std::vector<std::pair<float, uint16_t>> d2;
    for (int j : part.bones) {
      const JointSpec& js = c.skeleton.joints[j];
      d2.push_back({distanceToSegmentSquared(s.positions[v], js.position, js.boneEnd), static_cast<uint16_t>(j)});
    }
    float nearest = d2[0].first;
    for (auto& e : d2) nearest = std::min(nearest, e.first);
    const float twoSigma2 = 2 * s.sigma[v] * s.sigma[v];
    for (auto& e : d2) e.first = std::exp(-(e.first - nearest) / twoSigma2);
    std::stable_sort(d2.begin(), d2.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    d2.resize(std::min<size_t>(4, d2.size()));
    // Influences under a thousandth of the largest are dropped (their slot says joint 0 with
    // weight 0, as the importer writes unused slots), so the file reads back exactly.
    while (d2.size() > 1 && d2.back().first < 1e-3f * d2.front().first) d2.pop_back();
    float sum = 0;
    for (auto& e : d2) sum += e.first;
    for (size_t k = 0; k < d2.size(); ++k) {
      prim.joints[v * 4 + k] = d2[k].second;
      prim.weights[v * 4 + k] = d2[k].first / sum;
    }
  }
}

std::vector<glm::vec3> areaWeightedNormals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    normals[a] += face, normals[b] += face, normals[c] += face;
  }
  for (glm::vec3& nrm : normals) {
    const float l = glm::length(nrm);
    nrm = l > 0 ? nrm / l : glm::vec3(0, 1, 0);
  }
  return normals;
}

// ---- The walk ----

constexpr int kKeys = 33;  // every 1/16 s over the 2 s cycle

AnimSampler rotationKeys(glm::vec3 axis, float (*degreesAt)(float phase, float side), float side) {
  AnimSampler s;
  s.width = 4;
  s.interpolation = Interpolation::Linear;
  for (int k = 0; k < kKeys; ++k) {
    const float t = LargeRigShape::kDuration * k / (kKeys - 1);
    const float phase = 2 * kPi * t / LargeRigShape::kDuration;
    const glm::quat q = glm::angleAxis(glm::radians(degreesAt(phase, side)), axis);
    s.times.push_back(t);
    s.values.insert(s.values.end(), {q.x, q.y, q.z, q.w});
  }
  return s;
}

Animation walk(const Character& c) {
  Animation a;
  a.name = "walk";
  a.end = LargeRigShape::kDuration;
  auto add = [&](int node, AnimSampler s, AnimPath path = AnimPath::Rotation) {
    a.channels.push_back({node, path, static_cast<int>(a.samplers.size())});
    a.samplers.push_back(std::move(s));
  };
  const glm::vec3 x(1, 0, 0), y(0, 1, 0);
  for (int side = 0; side < 2; ++side) {
    const float sgn = side == 0 ? 1.0f : -1.0f;  // the legs and arms swing in opposition
    // Positive about +x takes a hanging limb backwards.
    add(c.upLeg[side], rotationKeys(x, [](float ph, float sd) { return 28.0f * sd * std::sin(ph); }, sgn));
    add(c.leg[side], rotationKeys(x, [](float ph, float sd) { return 8.0f + 30.0f * (0.5f + 0.5f * std::sin(sd * ph + 0.6f)); }, sgn));
    add(c.upperArm[side], rotationKeys(x, [](float ph, float sd) { return -30.0f * sd * std::sin(ph); }, sgn));
    add(c.forearm[side], rotationKeys(x, [](float ph, float sd) { return -(12.0f + 14.0f * (0.5f - 0.5f * sd * std::sin(ph))); }, sgn));
  }
  // The shoulders turn with the forward arm (negative about +y brings the left one forward), the
  // neck turns back so the head keeps looking ahead.
  add(c.spine1, rotationKeys(y, [](float ph, float) { return -9.0f * std::sin(ph); }, 1));
  add(c.chest, rotationKeys(y, [](float ph, float) { return -7.0f * std::sin(ph); }, 1));
  add(c.neck, rotationKeys(y, [](float ph, float) { return 8.0f * std::sin(ph); }, 1));
  AnimSampler bob;
  bob.width = 3;
  bob.interpolation = Interpolation::Linear;
  const glm::vec3 hips = c.skeleton.at(c.hips) - c.skeleton.at(c.skeleton.joints[c.hips].parent);
  for (int k = 0; k < kKeys; ++k) {
    const float t = LargeRigShape::kDuration * k / (kKeys - 1);
    const float phase = 2 * kPi * t / LargeRigShape::kDuration;
    bob.times.push_back(t);
    bob.values.insert(bob.values.end(), {hips.x, hips.y + 0.02f * std::cos(2 * phase), hips.z});
  }
  add(c.hips, bob, AnimPath::Translation);
  return a;
}

}  // namespace

Model makeLargeRig(size_t vertices) {
  const Character c = buildCharacter();
  const double density = densityFor(c.parts, std::max(vertices, LargeRigShape::kMinVertices));
  Surface surface;
  for (size_t i = 0; i < c.parts.size(); ++i) emitPart(c.parts[i], static_cast<uint32_t>(i), gridFor(c.parts[i], density), surface);

  Model m;
  m.path = "large_rig_" + std::to_string(vertices) + ".glb";
  const auto& joints = c.skeleton.joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    Node n;
    n.name = joints[j].name;
    n.parent = joints[j].parent;
    n.rest.translation = joints[j].position - (n.parent >= 0 ? joints[n.parent].position : glm::vec3(0.0f));
    n.restMatrix = toMatrix(n.rest);
    if (n.parent >= 0) m.nodes[n.parent].children.push_back(static_cast<int>(j));
    m.nodes.push_back(n);
  }
  Node body;
  body.name = "Body";
  body.mesh = 0;
  body.skin = 0;
  m.nodes.push_back(body);
  for (size_t i = 0; i < m.nodes.size(); ++i) m.nodeOrder.push_back(static_cast<int>(i));  // parents come first

  Primitive prim;
  prim.positions = surface.positions;
  prim.indices = surface.indices;
  prim.normals = areaWeightedNormals(prim.positions, prim.indices);
  weigh(c, surface, prim);
  prim.material = 0;
  Mesh mesh;
  mesh.name = "Body";
  mesh.primitives = {std::move(prim)};
  m.meshes = {std::move(mesh)};

  Skin skin;
  skin.name = "Skeleton";
  skin.skeleton = 0;
  for (size_t j = 0; j < joints.size(); ++j) {
    skin.joints.push_back(static_cast<int>(j));
    skin.inverseBind.push_back(glm::translate(glm::mat4(1.0f), -joints[j].position));
  }
  skin.root = findRootJoint(m, skin);
  m.skins = {skin};
  m.animations = {walk(c)};
  Material skinTone;
  skinTone.name = "Skin";
  skinTone.baseColorFactor = glm::vec4(0.80f, 0.62f, 0.52f, 1.0f);
  m.materials = {skinTone};
  m.scenes = {Scene{"Scene", {0, static_cast<int>(joints.size())}}};
  m.defaultScene = 0;
  return m;
}

}  // namespace skin
