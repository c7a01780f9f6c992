#include "core/motion/humanoid.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>

#include "core/rig/pose.h"

namespace skin {

const std::vector<HumanoidBone>& humanoidBones() {
  static const std::vector<HumanoidBone> bones = {
      {"hips", "", "spine"},
      {"spine", "hips", "chest"},
      {"chest", "spine", "upperChest"},
      {"upperChest", "chest", "neck"},
      {"neck", "upperChest", "head"},
      {"head", "neck", ""},
      {"leftUpperLeg", "hips", "leftLowerLeg"},
      {"leftLowerLeg", "leftUpperLeg", "leftFoot"},
      {"leftFoot", "leftLowerLeg", "leftToes"},
      {"leftToes", "leftFoot", ""},
      {"rightUpperLeg", "hips", "rightLowerLeg"},
      {"rightLowerLeg", "rightUpperLeg", "rightFoot"},
      {"rightFoot", "rightLowerLeg", "rightToes"},
      {"rightToes", "rightFoot", ""},
      {"leftShoulder", "upperChest", "leftUpperArm"},
      {"leftUpperArm", "leftShoulder", "leftLowerArm"},
      {"leftLowerArm", "leftUpperArm", "leftHand"},
      {"leftHand", "leftLowerArm", ""},
      {"rightShoulder", "upperChest", "rightUpperArm"},
      {"rightUpperArm", "rightShoulder", "rightLowerArm"},
      {"rightLowerArm", "rightUpperArm", "rightHand"},
      {"rightHand", "rightLowerArm", ""},
  };
  return bones;
}

int humanoidBoneIndex(const std::string& name) {
  const auto& bones = humanoidBones();
  for (size_t i = 0; i < bones.size(); ++i)
    if (name == bones[i].name) return static_cast<int>(i);
  return -1;
}

bool isLimbBone(const std::string& b) {
  for (const char* limb : {"UpperArm", "LowerArm", "UpperLeg", "LowerLeg"})
    if (b == std::string("left") + limb || b == std::string("right") + limb) return true;
  return false;
}

int HumanoidMatch::nodeOf(const std::string& bone) const {
  const int i = humanoidBoneIndex(bone);
  return i >= 0 && i < static_cast<int>(node.size()) ? node[i] : -1;
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Words of a name: split at anything not a letter or digit, and at camelCase boundaries
// ("LeftUpLeg" -> Left Up Leg, "LHipJoint" -> L Hip Joint); digits stay with their word ("Spine1").
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur), cur.clear();
  };
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (std::isupper(c) && !cur.empty()) {
      const unsigned char prev = static_cast<unsigned char>(cur.back());
      const bool nextLower = i + 1 < s.size() && std::islower(static_cast<unsigned char>(s[i + 1]));
      if (std::islower(prev) || std::isdigit(prev) || (std::isupper(prev) && nextLower)) flush();
    }
    cur += static_cast<char>(c);
  }
  flush();
  return out;
}

bool isWord(const std::string& w, std::initializer_list<const char*> list) {
  const std::string l = lower(w);
  for (const char* x : list)
    if (l == x) return true;
  return false;
}

Side sideWord(const std::string& w) {
  if (isWord(w, {"l", "left", "lt"})) return Side::Left;
  if (isWord(w, {"r", "right", "rt"})) return Side::Right;
  return Side::Center;
}

// Which sides an alias accepts.
enum class Sided { Yes, No };

struct Alias {
  const char* core;
  const char* bone;  // canonical name for Sided::No, the side-less stem ("UpperArm") for Sided::Yes
  float confidence;
  Sided sided;
};

// Name stems of the conventions: Mixamo / Ready Player Me / MotionBuilder (LeftUpLeg, LeftLeg,
// LeftArm, LeftForeArm, Spine1), CMU and 3ds Max (LeftHip, LeftKnee, LeftAnkle, LeftCollar,
// LeftShoulder = upper arm, LeftElbow, LeftWrist, lowerback, Chest2), Biped (Bip01 L Thigh, Calf,
// Clavicle, UpperArm, Forearm), Blender and rigify (thigh.L, shin.L, upper_arm.L, forearm.L),
// Unreal (thigh_l, calf_l, ball_l, spine_01), RobotExpressive (UpperLeg.L, Abdomen, Torso).
const std::vector<Alias>& aliases() {
  static const std::vector<Alias> table = {
      {"hips", "hips", 1.0f, Sided::No},
      {"hip", "hips", 0.9f, Sided::No},
      {"pelvis", "hips", 1.0f, Sided::No},
      // Numbered spines (each could be any of the three: the chain order decides).
      {"spine", "spine", 1.0f, Sided::No},     {"spine", "chest", 0.7f, Sided::No},
      {"spine", "upperChest", 0.7f, Sided::No},
      {"spine0", "spine", 0.9f, Sided::No},    {"spine00", "spine", 0.9f, Sided::No},
      {"spine01", "spine", 0.9f, Sided::No},   {"spine01", "chest", 0.8f, Sided::No},
      {"spine1", "chest", 0.9f, Sided::No},    {"spine1", "spine", 0.8f, Sided::No},
      {"spine1", "upperChest", 0.8f, Sided::No},
      {"spine001", "chest", 0.9f, Sided::No},  {"spine001", "spine", 0.8f, Sided::No},
      {"spine02", "chest", 0.9f, Sided::No},   {"spine02", "upperChest", 0.8f, Sided::No},
      {"spine2", "upperChest", 0.9f, Sided::No}, {"spine2", "chest", 0.8f, Sided::No},
      {"spine002", "upperChest", 0.9f, Sided::No}, {"spine002", "chest", 0.8f, Sided::No},
      {"spine03", "upperChest", 0.9f, Sided::No}, {"spine3", "upperChest", 0.8f, Sided::No},
      {"spine003", "upperChest", 0.8f, Sided::No},
      {"lowerback", "spine", 1.0f, Sided::No}, {"abdomen", "spine", 1.0f, Sided::No},
      {"waist", "spine", 0.9f, Sided::No},     {"spinelower", "spine", 1.0f, Sided::No},
      {"chest", "chest", 1.0f, Sided::No},     {"chest", "upperChest", 0.6f, Sided::No},
      {"torso", "chest", 0.8f, Sided::No},     {"torso", "spine", 0.6f, Sided::No},
      {"upperback", "chest", 0.8f, Sided::No}, {"spineupper", "chest", 0.9f, Sided::No},
      {"chest2", "upperChest", 1.0f, Sided::No}, {"chest1", "upperChest", 0.9f, Sided::No},
      {"upperchest", "upperChest", 1.0f, Sided::No}, {"chestupper", "upperChest", 1.0f, Sided::No},
      {"neck", "neck", 1.0f, Sided::No},       {"neck1", "neck", 0.9f, Sided::No},
      {"neck01", "neck", 0.9f, Sided::No},     {"neckbase", "neck", 0.9f, Sided::No},
      {"head", "head", 1.0f, Sided::No},
      // Legs.
      {"upleg", "UpperLeg", 1.0f, Sided::Yes}, {"upperleg", "UpperLeg", 1.0f, Sided::Yes},
      {"thigh", "UpperLeg", 1.0f, Sided::Yes}, {"legupper", "UpperLeg", 1.0f, Sided::Yes},
      {"hip", "UpperLeg", 0.9f, Sided::Yes},   {"uleg", "UpperLeg", 0.9f, Sided::Yes},
      {"femur", "UpperLeg", 0.9f, Sided::Yes},
      {"leg", "LowerLeg", 0.9f, Sided::Yes},   {"lowerleg", "LowerLeg", 1.0f, Sided::Yes},
      {"shin", "LowerLeg", 1.0f, Sided::Yes},  {"knee", "LowerLeg", 1.0f, Sided::Yes},
      {"calf", "LowerLeg", 1.0f, Sided::Yes},  {"leglower", "LowerLeg", 1.0f, Sided::Yes},
      {"loleg", "LowerLeg", 0.9f, Sided::Yes}, {"shank", "LowerLeg", 0.9f, Sided::Yes},
      {"foot", "Foot", 1.0f, Sided::Yes},      {"ankle", "Foot", 1.0f, Sided::Yes},
      {"toe", "Toes", 1.0f, Sided::Yes},       {"toes", "Toes", 1.0f, Sided::Yes},
      {"toebase", "Toes", 1.0f, Sided::Yes},   {"toe0", "Toes", 0.9f, Sided::Yes},
      {"ball", "Toes", 0.9f, Sided::Yes},
      // Arms. "shoulder" is a clavicle in Mixamo and Blender, an upper arm in CMU's files.
      {"collar", "Shoulder", 1.0f, Sided::Yes}, {"clavicle", "Shoulder", 1.0f, Sided::Yes},
      {"shoulder", "Shoulder", 0.8f, Sided::Yes}, {"shoulder", "UpperArm", 0.8f, Sided::Yes},
      {"arm", "UpperArm", 0.9f, Sided::Yes},   {"upperarm", "UpperArm", 1.0f, Sided::Yes},
      {"uparm", "UpperArm", 1.0f, Sided::Yes}, {"armupper", "UpperArm", 1.0f, Sided::Yes},
      {"forearm", "LowerArm", 1.0f, Sided::Yes}, {"lowerarm", "LowerArm", 1.0f, Sided::Yes},
      {"elbow", "LowerArm", 1.0f, Sided::Yes}, {"armlower", "LowerArm", 1.0f, Sided::Yes},
      {"loarm", "LowerArm", 0.9f, Sided::Yes},
      {"hand", "Hand", 1.0f, Sided::Yes},      {"wrist", "Hand", 1.0f, Sided::Yes},
  };
  return table;
}

// Rig prefixes and suffixes that say nothing about the bone.
bool isNoiseWord(const std::string& w) {
  return isWord(w, {"bip01", "bip001", "bip", "def", "org", "mch", "mixamorig", "mixamorig1", "mixamorig2", "cc",
                    "base", "armature", "jnt", "bn", "b"});
}

}  // namespace

std::vector<NormalisedName> normaliseBoneName(const std::string& name) {
  std::string s = name;
  // Namespaces: "mixamorig:Hips", "Armature|Hips", "rig/Hips".
  for (char sep : {':', '|', '/'})
    if (const size_t at = s.rfind(sep); at != std::string::npos) s = s.substr(at + 1);
  std::vector<std::string> w = words(s);
  while (!w.empty() && isNoiseWord(w.front())) w.erase(w.begin());
  while (!w.empty() && isNoiseWord(w.back())) w.pop_back();
  // An exporter's node counter after the side ("DEF-thigh.L_023": Sketchfab's FBX conversion
  // numbers every node) says nothing about the bone.
  auto allDigits = [](const std::string& x) {
    return !x.empty() && std::all_of(x.begin(), x.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (w.size() > 2 && allDigits(w.back()) && sideWord(w[w.size() - 2]) != Side::Center) w.pop_back();
  NormalisedName literal;
  if (w.size() > 1) {
    if (Side side = sideWord(w.front()); side != Side::Center) {
      literal.side = side;
      w.erase(w.begin());
    } else if (Side back = sideWord(w.back()); back != Side::Center) {
      literal.side = back;
      w.pop_back();
    }
  }
  for (const std::string& x : w) literal.core += lower(x);
  std::vector<NormalisedName> out{literal};
  // CMU's "lhand", "rfingers": a bare lower-case side letter glued to the word.
  if (literal.side == Side::Center && literal.core.size() > 2 && (literal.core[0] == 'l' || literal.core[0] == 'r') &&
      !w.empty() && std::islower(static_cast<unsigned char>(w.front()[0]))) {
    NormalisedName glued;
    glued.side = literal.core[0] == 'l' ? Side::Left : Side::Right;
    glued.core = literal.core.substr(1);
    glued.weakSide = true;
    out.push_back(glued);
  }
  return out;
}

std::vector<NameCandidate> boneCandidates(const std::string& name) {
  std::vector<NameCandidate> out;
  for (const NormalisedName& n : normaliseBoneName(name)) {
    for (const Alias& a : aliases()) {
      if (n.core != a.core) continue;
      std::string bone;
      if (a.sided == Sided::No) {
        if (n.side != Side::Center) continue;
        bone = a.bone;
      } else {
        if (n.side == Side::Center) continue;
        bone = std::string(n.side == Side::Left ? "left" : "right") + a.bone;
      }
      const float c = a.confidence * (n.weakSide ? 0.9f : 1.0f);
      auto same = std::find_if(out.begin(), out.end(), [&](const NameCandidate& x) { return x.bone == bone; });
      if (same == out.end()) out.push_back({bone, c});
      else same->confidence = std::max(same->confidence, c);
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const NameCandidate& a, const NameCandidate& b) { return a.confidence > b.confidence; });
  return out;
}

namespace {

// The hierarchy with constant-time ancestor tests (entry and exit numbers of a depth-first walk):
// a deep BVH chain must not make the chain search slow.
struct Tree {
  const Model& model;
  std::vector<int> depth, enter, leave;
  std::vector<glm::vec3> restPosition;
  float size = 1;
  mutable std::map<std::pair<int, int>, bool> attached;

  explicit Tree(const Model& m)
      : model(m), depth(m.nodes.size(), 0), enter(m.nodes.size(), 0), leave(m.nodes.size(), 0), restPosition(m.nodes.size()) {
    for (int n : m.nodeOrder) depth[n] = m.nodes[n].parent >= 0 ? depth[m.nodes[n].parent] + 1 : 0;
    int clock = 0;
    std::vector<std::pair<int, size_t>> stack;
    for (size_t r = 0; r < m.nodes.size(); ++r) {
      if (m.nodes[r].parent >= 0) continue;
      stack.push_back({static_cast<int>(r), 0});
      enter[r] = clock++;
      while (!stack.empty()) {
        auto& [n, next] = stack.back();
        if (next < m.nodes[n].children.size()) {
          const int c = m.nodes[n].children[next++];
          enter[c] = clock++;
          stack.push_back({c, 0});
        } else {
          leave[n] = clock++;
          stack.pop_back();
        }
      }
    }
    const auto world = worldTransforms(m, restPose(m));
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (size_t n = 0; n < world.size(); ++n) {
      restPosition[n] = glm::vec3(world[n][3]);
      lo = glm::min(lo, restPosition[n]);
      hi = glm::max(hi, restPosition[n]);
    }
    if (!world.empty()) size = std::max(glm::length(hi - lo), 1e-6f);
  }
  // a is a strict ancestor of b.
  bool above(int a, int b) const { return a != b && enter[a] < enter[b] && leave[b] < leave[a]; }
  int commonAncestor(int a, int b) const {
    for (int x = a; x >= 0; x = model.nodes[x].parent)
      if (x == b || above(x, b)) return x;
    return -1;
  }
  // Not below `a` in the hierarchy but sitting where something below it ends (RobotExpressive's
  // feet are IK targets parented to the root, placed at the lower legs' ends).
  bool attachedBelow(int a, int b) const {
    auto [it, fresh] = attached.try_emplace({a, b}, false);
    if (fresh)
      for (size_t n = 0; n < model.nodes.size() && !it->second; ++n)
        it->second = above(a, static_cast<int>(n)) && glm::length(restPosition[n] - restPosition[b]) < 0.01f * size;
    return it->second;
  }
};

struct Candidate {
  int node;
  float confidence;
};

// The best assignment of a chain's bones to candidate nodes: each assigned bone a descendant of
// the one before (or attached to it, allowed where `attachable`), the first below `root`; the
// score adds confidences and a little for each pair of consecutive bones both assigned, so that
// {upperArm, lowerArm, hand} beats {shoulder, -, lowerArm, hand} for CMU's LeftShoulder.
struct ChainResult {
  std::vector<int> node;
  std::vector<float> confidence;
  float score = 0;
};

ChainResult bestChain(const Tree& tree, int root, const std::vector<std::vector<Candidate>>& cands,
                      const std::vector<char>& used, bool attachable) {
  const size_t n = cands.size();
  ChainResult best, cur;
  best.node.assign(n, -1), best.confidence.assign(n, 0);
  cur = best;
  std::function<void(size_t, int, bool, float)> walk = [&](size_t i, int last, bool lastAssigned, float score) {
    if (i == n) {
      if (score > best.score + 1e-6f) best = cur, best.score = score;
      return;
    }
    cur.node[i] = -1, cur.confidence[i] = 0;
    walk(i + 1, last, false, score);
    for (const Candidate& c : cands[i]) {
      if (used[c.node]) continue;
      float factor = 1;
      if (last < 0) {
        if (root >= 0 && !tree.above(root, c.node)) continue;
      } else if (!tree.above(last, c.node)) {
        if (!attachable || !tree.attachedBelow(last, c.node)) continue;
        factor = 0.8f;
      }
      cur.node[i] = c.node, cur.confidence[i] = c.confidence * factor;
      walk(i + 1, c.node, true, score + c.confidence * factor + (lastAssigned ? 0.1f : 0.0f));
      cur.node[i] = -1, cur.confidence[i] = 0;
    }
  };
  walk(0, -1, false, 0);
  return best;
}

}  // namespace

HumanoidMatch matchHumanoid(const Model& model, int skin) {
  const auto& bones = humanoidBones();
  HumanoidMatch match;
  match.node.assign(bones.size(), -1);
  match.confidence.assign(bones.size(), 0);
  if (model.avatar.isVrm()) {
    for (const HumanBone& hb : model.avatar.humanBones) {
      const int i = humanoidBoneIndex(hb.name);
      if (i >= 0 && hb.node >= 0 && hb.node < static_cast<int>(model.nodes.size()))
        match.node[i] = hb.node, match.confidence[i] = 1;
    }
    return match;
  }
  std::vector<char> eligible(model.nodes.size(), model.skins.empty() ? 1 : 0);
  for (size_t s = 0; s < model.skins.size(); ++s)
    if (skin < 0 || static_cast<int>(s) == skin)
      for (int j : model.skins[s].joints)
        if (j >= 0 && j < static_cast<int>(model.nodes.size())) eligible[j] = 1;
  Tree tree(model);
  // Candidates per bone, shallowest first (the first of two "Hips" is the real one).
  std::vector<std::vector<Candidate>> cands(bones.size());
  for (int n : model.nodeOrder) {
    if (!eligible[n]) continue;
    for (const NameCandidate& c : boneCandidates(model.nodes[n].name))
      cands[humanoidBoneIndex(c.bone)].push_back({n, c.confidence});
  }
  for (auto& list : cands) {
    std::stable_sort(list.begin(), list.end(), [&](const Candidate& a, const Candidate& b) {
      return tree.depth[a.node] != tree.depth[b.node] ? tree.depth[a.node] < tree.depth[b.node] : a.confidence > b.confidence;
    });
    if (list.size() > 6) list.resize(6);
  }
  auto idx = [](const char* b) { return humanoidBoneIndex(b); };
  // The hips: the named one, unless the legs hang elsewhere; then where legs and it meet
  // (RobotExpressive's "Hips" is a pelvis joint under "Body", which carries legs and spine).
  int hips = -1;
  float hipsConfidence = 0;
  for (const Candidate& c : cands[idx("hips")])
    if (hips < 0) hips = c.node, hipsConfidence = c.confidence;
  std::vector<int> legs;
  for (const char* b : {"leftUpperLeg", "rightUpperLeg"})
    if (!cands[idx(b)].empty()) legs.push_back(cands[idx(b)][0].node);
  auto meetOf = [&](int start) {
    int meet = start;
    for (int l : legs) meet = meet >= 0 ? tree.commonAncestor(meet, l) : -1;
    return meet;
  };
  if (hips >= 0 && !std::all_of(legs.begin(), legs.end(), [&](int l) { return tree.above(hips, l); })) {
    if (const int meet = meetOf(hips); meet >= 0 && eligible[meet]) hips = meet, hipsConfidence = 0.7f;
  } else if (hips < 0 && legs.size() == 2) {
    if (const int meet = meetOf(legs[0]); meet >= 0 && eligible[meet]) hips = meet, hipsConfidence = 0.5f;
  }
  if (hips < 0) return match;
  match.node[idx("hips")] = hips;
  match.confidence[idx("hips")] = hipsConfidence;
  std::vector<char> used(model.nodes.size(), 0);
  used[hips] = 1;
  auto assign = [&](std::initializer_list<const char*> chain, bool attachable) {
    std::vector<std::vector<Candidate>> c;
    for (const char* b : chain) c.push_back(cands[idx(b)]);
    ChainResult r = bestChain(tree, hips, c, used, attachable);
    size_t i = 0;
    for (const char* b : chain) {
      if (r.node[i] >= 0) {
        match.node[idx(b)] = r.node[i];
        match.confidence[idx(b)] = r.confidence[i];
        used[r.node[i]] = 1;
      }
      ++i;
    }
  };
  assign({"spine", "chest", "upperChest", "neck", "head"}, false);
  assign({"leftUpperLeg", "leftLowerLeg", "leftFoot", "leftToes"}, true);
  assign({"rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes"}, true);
  assign({"leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand"}, false);
  assign({"rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand"}, false);
  return match;
}

}  // namespace skin
