#pragma once
// Humanoid skeletons built in code for the retargeting tests: the same body under the naming
// conventions of Mixamo, CMU (3ds Max friendly BVH) and Blender, in a T-pose or an A-pose, with a
// procedural walk (hips forward, legs and arms swinging, a little spine twist) keyed per role so
// that any of them can be the source.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model.h"
#include "core/rig/pose.h"

namespace skin::test {

struct BoneSpec {
  std::string name, parent;  // parent "" for the root
  glm::vec3 offset;          // rest translation in the parent
  std::string role;          // canonical humanoid bone it plays, "" for extras (CMU's LHipJoint)
};

// Nodes in the order given (parents first), one skin over all of them (inverse bind = inverse
// rest world), identity rest rotations unless `restRotation` names some.
inline Model buildSkeleton(const std::vector<BoneSpec>& bones, const std::map<std::string, glm::quat>& restRotation = {}) {
  Model m;
  std::map<std::string, int> index;
  for (const BoneSpec& b : bones) {
    Node n;
    n.name = b.name;
    n.rest.translation = b.offset;
    if (auto it = restRotation.find(b.name); it != restRotation.end()) n.rest.rotation = it->second;
    n.parent = b.parent.empty() ? -1 : index.at(b.parent);
    const int i = static_cast<int>(m.nodes.size());
    if (n.parent >= 0) m.nodes[n.parent].children.push_back(i);
    index[b.name] = i;
    m.nodes.push_back(n);
    m.nodeOrder.push_back(i);
  }
  Skin s;
  for (size_t i = 0; i < m.nodes.size(); ++i) s.joints.push_back(static_cast<int>(i));
  const auto world = worldTransforms(m, restPose(m));
  for (int j : s.joints) s.inverseBind.push_back(glm::inverse(world[j]));
  m.skins.push_back(s);
  Scene scene;
  scene.roots.push_back(0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

enum class Convention { Mixamo, Cmu, Blender };

// `armDegrees` below horizontal: 0 a T-pose, 45 an A-pose. `size` scales every offset.
inline std::vector<BoneSpec> humanoidSpec(Convention c, float armDegrees = 0, float size = 1) {
  const float a = glm::radians(armDegrees);
  auto arm = [&](float side, float length) { return glm::vec3(side * std::cos(a), -std::sin(a), 0) * length; };
  std::map<std::string, std::string> n;  // role -> name
  if (c == Convention::Mixamo) {
    n = {{"hips", "mixamorig:Hips"}, {"spine", "mixamorig:Spine"}, {"chest", "mixamorig:Spine1"},
         {"upperChest", "mixamorig:Spine2"}, {"neck", "mixamorig:Neck"}, {"head", "mixamorig:Head"}};
    for (auto [s, S] : {std::pair{"left", "Left"}, std::pair{"right", "Right"}}) {
      const std::string p = std::string("mixamorig:") + S;
      n[std::string(s) + "Shoulder"] = p + "Shoulder";
      n[std::string(s) + "UpperArm"] = p + "Arm";
      n[std::string(s) + "LowerArm"] = p + "ForeArm";
      n[std::string(s) + "Hand"] = p + "Hand";
      n[std::string(s) + "UpperLeg"] = p + "UpLeg";
      n[std::string(s) + "LowerLeg"] = p + "Leg";
      n[std::string(s) + "Foot"] = p + "Foot";
      n[std::string(s) + "Toes"] = p + "ToeBase";
    }
  } else if (c == Convention::Cmu) {
    n = {{"hips", "Hips"}, {"spine", "lowerback"}, {"chest", "Chest"}, {"upperChest", "Chest2"}, {"neck", "Neck"}, {"head", "Head"}};
    for (auto [s, S] : {std::pair{"left", "Left"}, std::pair{"right", "Right"}}) {
      n[std::string(s) + "Shoulder"] = std::string(S) + "Collar";
      n[std::string(s) + "UpperArm"] = std::string(S) + "Shoulder";
      n[std::string(s) + "LowerArm"] = std::string(S) + "Elbow";
      n[std::string(s) + "Hand"] = std::string(S) + "Wrist";
      n[std::string(s) + "UpperLeg"] = std::string(S) + "Hip";
      n[std::string(s) + "LowerLeg"] = std::string(S) + "Knee";
      n[std::string(s) + "Foot"] = std::string(S) + "Ankle";
      n[std::string(s) + "Toes"] = std::string(S) + "Toe";
    }
  } else {
    n = {{"hips", "pelvis"}, {"spine", "spine"}, {"chest", "spine.001"}, {"upperChest", "spine.002"}, {"neck", "neck"}, {"head", "head"}};
    for (auto [s, S] : {std::pair{"left", "L"}, std::pair{"right", "R"}}) {
      const std::string x = std::string(".") + S;
      n[std::string(s) + "Shoulder"] = "shoulder" + x;
      n[std::string(s) + "UpperArm"] = "upper_arm" + x;
      n[std::string(s) + "LowerArm"] = "forearm" + x;
      n[std::string(s) + "Hand"] = "hand" + x;
      n[std::string(s) + "UpperLeg"] = "thigh" + x;
      n[std::string(s) + "LowerLeg"] = "shin" + x;
      n[std::string(s) + "Foot"] = "foot" + x;
      n[std::string(s) + "Toes"] = "toe" + x;
    }
  }
  const float k = size;
  std::vector<BoneSpec> b;
  auto add = [&](const std::string& role, const std::string& parentRole, glm::vec3 offset) {
    b.push_back({n.at(role), parentRole.empty() ? "" : n.count(parentRole) ? n.at(parentRole) : parentRole, offset * k, role});
  };
  auto extra = [&](const std::string& name, const std::string& parentName, glm::vec3 offset) {
    b.push_back({name, parentName, offset * k, ""});
  };
  add("hips", "", {0, 1.0f, 0});
  if (c == Convention::Cmu) {
    add("spine", "hips", {0, 0, 0});  // CMU's lowerback sits on the hips
    add("chest", "spine", {0, 0.25f, 0});
  } else {
    add("spine", "hips", {0, 0.1f, 0});
    add("chest", "spine", {0, 0.15f, 0});
  }
  add("upperChest", "chest", {0, 0.15f, 0});
  add("neck", "upperChest", {0, 0.12f, 0});
  add("head", "neck", {0, 0.1f, 0});
  extra(n.at("head") + "_End", n.at("head"), {0, 0.2f, 0});
  for (float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "left" : "right";
    add(s + "Shoulder", "upperChest", {side * 0.03f, 0.08f, 0});
    add(s + "UpperArm", s + "Shoulder", {side * 0.15f, 0, 0});
    add(s + "LowerArm", s + "UpperArm", arm(side, 0.3f));
    add(s + "Hand", s + "LowerArm", arm(side, 0.25f));
    extra(n.at(s + "Hand") + "_End", n.at(s + "Hand"), arm(side, 0.1f));
    std::string legParent = n.at("hips");
    if (c == Convention::Cmu) {  // LHipJoint: a zero-length bone from the hips
      const std::string hj = side > 0 ? "LHipJoint" : "RHipJoint";
      extra(hj, legParent, {0, 0, 0});
      legParent = hj;
    }
    b.push_back({n.at(s + "UpperLeg"), legParent, glm::vec3(side * 0.1f, -0.05f, 0) * k, s + "UpperLeg"});
    add(s + "LowerLeg", s + "UpperLeg", {0, -0.45f, 0});
    add(s + "Foot", s + "LowerLeg", {0, -0.42f, 0});
    add(s + "Toes", s + "Foot", {0, -0.06f, 0.12f});
    extra(n.at(s + "Toes") + "_End", n.at(s + "Toes"), {0, 0, 0.05f});
  }
  return b;
}

inline Model humanoid(Convention c, float armDegrees = 0, float size = 1) { return buildSkeleton(humanoidSpec(c, armDegrees, size)); }

// A walk of `seconds` at `fps` keyed on `model` by role (the spec it was built from): the hips
// move forward along +Z at `speed` (in the model's units per second) with a small bob, legs and
// arms swing about X, knees and elbows bend, the spine twists about Y.
inline Animation walk(const Model& model, const std::vector<BoneSpec>& spec, float speed = 1, float seconds = 1, float fps = 30) {
  Animation a;
  a.name = "walk";
  const int frames = static_cast<int>(seconds * fps) + 1;
  std::vector<float> times;
  for (int f = 0; f < frames; ++f) times.push_back(f / fps);
  auto nodeOf = [&](const std::string& role) {
    for (const BoneSpec& b : spec)
      if (b.role == role)
        for (size_t i = 0; i < model.nodes.size(); ++i)
          if (model.nodes[i].name == b.name) return static_cast<int>(i);
    return -1;
  };
  auto rotation = [&](const std::string& role, auto angleAt) {
    const int node = nodeOf(role);
    if (node < 0) return;
    AnimSampler s{Interpolation::Linear, times, {}, 4};
    for (float t : times) {
      const glm::quat q = model.nodes[node].rest.rotation * angleAt(t);
      s.values.insert(s.values.end(), {q.x, q.y, q.z, q.w});
    }
    a.channels.push_back({node, AnimPath::Rotation, static_cast<int>(a.samplers.size())});
    a.samplers.push_back(s);
  };
  const float w = 2 * float(M_PI);  // one stride per second
  auto about = [](float angle, glm::vec3 axis) { return glm::angleAxis(angle, axis); };
  const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  rotation("hips", [&](float t) { return about(0.1f * std::sin(w * t), Y); });
  rotation("spine", [&](float t) { return about(-0.15f * std::sin(w * t), Y) * about(0.05f, X); });
  rotation("chest", [&](float t) { return about(0.1f * std::sin(w * t), Z); });
  rotation("neck", [&](float t) { return about(0.1f * std::cos(w * t), X); });
  for (float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "left" : "right";
    rotation(s + "UpperLeg", [&](float t) { return about(side * 0.5f * std::sin(w * t), X) * about(side * 0.05f, Z); });
    rotation(s + "LowerLeg", [&](float t) { return about(0.4f + 0.4f * std::sin(w * t + side), X); });
    rotation(s + "Foot", [&](float t) { return about(-0.2f * std::sin(w * t), X); });
    rotation(s + "Shoulder", [&](float t) { return about(side * 0.05f * std::sin(w * t), Z); });
    rotation(s + "UpperArm", [&](float t) { return about(-side * 0.4f * std::sin(w * t), X) * about(side * -0.6f, Z) * about(0.3f * std::sin(w * t), Y); });
    rotation(s + "LowerArm", [&](float t) { return about(-0.3f - 0.2f * std::sin(w * t), Y); });
    rotation(s + "Hand", [&](float t) { return about(0.3f * std::sin(w * t), Z); });
  }
  const int hips = nodeOf("hips");
  AnimSampler tr{Interpolation::Linear, times, {}, 3};
  const glm::vec3 rest = model.nodes[hips].rest.translation;
  const float size = rest.y;  // the hips' rest height sets the scale of the bob
  for (float t : times) {
    const glm::vec3 p = rest + glm::vec3(0, 0.03f * size * std::cos(2 * w * t), speed * t);
    tr.values.insert(tr.values.end(), {p.x, p.y, p.z});
  }
  a.channels.push_back({hips, AnimPath::Translation, static_cast<int>(a.samplers.size())});
  a.samplers.push_back(tr);
  a.start = 0;
  a.end = times.back();
  return a;
}

}  // namespace skin::test
