#include "core/gltf/vrm.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <set>
#include <tiny_gltf.h>

namespace skin::gltf {
namespace {

using tinygltf::Value;

// ---- tinygltf::Value without its asserts: every lookup checks the type first.
const Value* member(const Value* v, const char* key) {
  if (!v || !v->IsObject() || !v->Has(key)) return nullptr;
  return &v->Get(key);
}
const Value* element(const Value* v, size_t i) {
  if (!v || !v->IsArray() || i >= v->ArrayLen()) return nullptr;
  return &v->Get(static_cast<int>(i));
}
std::string text(const Value* v) { return v && v->IsString() ? v->Get<std::string>() : std::string(); }
// A JSON number that is a whole, non-negative int (1 and 1.0 alike), else -1.
int index(const Value* v) {
  if (!v || !v->IsNumber()) return -1;
  const double d = v->GetNumberAsDouble();
  if (!(d >= 0) || d > INT_MAX || d != std::floor(d)) return -1;
  return static_cast<int>(d);
}

const std::vector<std::string>& bones1() {
  static const std::vector<std::string> names = {
      "hips", "spine", "chest", "upperChest", "neck", "head", "leftEye", "rightEye", "jaw",
      "leftUpperLeg", "leftLowerLeg", "leftFoot", "leftToes", "rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes",
      "leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand",
      "rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand",
      "leftThumbMetacarpal", "leftThumbProximal", "leftThumbDistal",
      "leftIndexProximal", "leftIndexIntermediate", "leftIndexDistal",
      "leftMiddleProximal", "leftMiddleIntermediate", "leftMiddleDistal",
      "leftRingProximal", "leftRingIntermediate", "leftRingDistal",
      "leftLittleProximal", "leftLittleIntermediate", "leftLittleDistal",
      "rightThumbMetacarpal", "rightThumbProximal", "rightThumbDistal",
      "rightIndexProximal", "rightIndexIntermediate", "rightIndexDistal",
      "rightMiddleProximal", "rightMiddleIntermediate", "rightMiddleDistal",
      "rightRingProximal", "rightRingIntermediate", "rightRingDistal",
      "rightLittleProximal", "rightLittleIntermediate", "rightLittleDistal"};
  return names;
}

// VRM 1.0's required bones (VRM 0.x also requires chest and neck; 1.0's list is the one
// retargeting relies on, so both versions are checked against it).
const std::vector<std::string>& requiredBones() {
  static const std::vector<std::string> names = {
      "hips", "spine", "head", "leftUpperLeg", "leftLowerLeg", "leftFoot", "rightUpperLeg", "rightLowerLeg",
      "rightFoot", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm", "rightHand"};
  return names;
}

// A VRM 0.x name in VRM 1.0's convention, or "" when 0.x has no such bone. 0.x names its three
// thumb bones Proximal, Intermediate, Distal; 1.0 calls the same bones Metacarpal, Proximal,
// Distal (as three-vrm renames them), so a 0.x "leftThumbProximal" is 1.0's "leftThumbMetacarpal".
std::string fromV0(const std::string& name) {
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    if (name == s + "ThumbProximal") return s + "ThumbMetacarpal";
    if (name == s + "ThumbIntermediate") return s + "ThumbProximal";
    if (name == s + "ThumbMetacarpal") return "";  // 1.0 only
  }
  const auto& all = bones1();
  return std::find(all.begin(), all.end(), name) != all.end() ? name : "";
}

struct Reader {
  const tinygltf::Model& g;
  const std::string& file;
  Model& model;
  Warnings& warnings;
  Avatar& a = model.avatar;
  std::map<std::string, std::string> boneAt;  // bone -> the place that gave it
  std::map<int, std::string> nodeAt;          // node -> its bone

  void warn(const std::string& w) { warnings.add(file + ": " + w); }

  // A node index at `place`, or -1 (warned) when it is missing or names no node.
  int node(const Value* v, const std::string& place) {
    const int n = index(v);
    if (!v) warn(place + ": missing");
    else if (n < 0) warn(place + ": is not a node index");
    else if (n >= static_cast<int>(g.nodes.size()))
      warn(place + ": node " + std::to_string(n) + " does not exist (the file has " + std::to_string(g.nodes.size()) +
           " nodes)");
    else return n;
    return -1;
  }

  void addBone(const std::string& name, int n, const std::string& place) {
    if (auto it = boneAt.find(name); it != boneAt.end()) {
      warn(place + ": " + name + " is mapped a second time (" + it->second + " is kept)");
      return;
    }
    if (auto it = nodeAt.find(n); it != nodeAt.end()) {
      warn(place + ": node " + std::to_string(n) + " is already " + it->second + " (a node is one bone at most); ignored");
      return;
    }
    boneAt[name] = place;
    nodeAt[n] = name;
    a.humanBones.push_back({name, n});
  }

  void finishBones(const std::string& humanoid) {
    const auto& order = bones1();
    auto rank = [&](const HumanBone& b) { return std::find(order.begin(), order.end(), b.name) - order.begin(); };
    std::stable_sort(a.humanBones.begin(), a.humanBones.end(),
                     [&](const HumanBone& x, const HumanBone& y) { return rank(x) < rank(y); });
    std::string missing;
    for (const auto& r : requiredBones())
      if (!boneAt.count(r)) missing += (missing.empty() ? "" : ", ") + r;
    if (!missing.empty()) warn(humanoid + ": no " + missing + " (required humanoid bones)");
  }

  // ---- VRM 0.x: extensions.VRM
  void v0(const Value& vrm) {
    const std::string base = "extensions.VRM";
    a.version = VrmVersion::V0;
    a.specVersion = text(member(&vrm, "specVersion"));
    const Value* meta = member(&vrm, "meta");
    a.title = text(member(meta, "title"));
    a.author = text(member(meta, "author"));
    a.licence = text(member(meta, "licenseName"));
    if (a.licence == "Other") a.licence = text(member(meta, "otherLicenseUrl"));

    const Value* bones = member(member(&vrm, "humanoid"), "humanBones");
    const std::string hb = base + ".humanoid.humanBones";
    if (!bones || !bones->IsArray()) warn(hb + ": missing or not an array (no humanoid bone map)");
    for (size_t i = 0; bones && i < bones->ArrayLen(); ++i) {
      const std::string place = hb + "[" + std::to_string(i) + "]";
      const Value* e = element(bones, i);
      const std::string bone = text(member(e, "bone"));
      const std::string name = fromV0(bone);
      if (bone.empty()) warn(place + ".bone: missing");
      else if (name.empty()) warn(place + ".bone: \"" + bone + "\" is not a VRM 0.x humanoid bone (ignored)");
      const int n = node(member(e, "node"), place + ".node");
      if (!name.empty() && n >= 0) addBone(name, n, place);
    }
    finishBones(base + ".humanoid");

    // Spring bones: each bone group lists chain roots; the chain is the root and every node below.
    const Value* sec = member(&vrm, "secondaryAnimation");
    const Value* groups = member(sec, "boneGroups");
    std::set<int> moved;
    int groupCount = 0;
    for (size_t i = 0; groups && i < groups->ArrayLen(); ++i) {
      const Value* roots = member(element(groups, i), "bones");
      ++groupCount;
      for (size_t k = 0; roots && k < roots->ArrayLen(); ++k) {
        const int r = node(element(roots, k), base + ".secondaryAnimation.boneGroups[" + std::to_string(i) + "].bones[" +
                                                  std::to_string(k) + "]");
        if (r < 0) continue;
        ++a.springChains;
        std::vector<int> stack{r};
        while (!stack.empty()) {  // the node tree is checked acyclic, `moved` stops repeats anyway
          const int n = stack.back();
          stack.pop_back();
          if (!moved.insert(n).second) continue;
          for (int c : model.nodes[n].children) stack.push_back(c);
        }
      }
    }
    a.springJoints = static_cast<int>(moved.size());
    const Value* colliderGroups = member(sec, "colliderGroups");
    for (size_t i = 0; colliderGroups && i < colliderGroups->ArrayLen(); ++i) {
      const Value* cg = element(colliderGroups, i);
      node(member(cg, "node"), base + ".secondaryAnimation.colliderGroups[" + std::to_string(i) + "].node");
      if (const Value* c = member(cg, "colliders")) a.colliders += static_cast<int>(c->ArrayLen());
    }
    if (groupCount)
      notSimulated(base + ".secondaryAnimation: " + std::to_string(groupCount) + " spring bone groups with " +
                   std::to_string(a.springChains) + " chains (" + std::to_string(a.springJoints) + " joints) and " +
                   std::to_string(a.colliders) + " colliders: spring bone chains are not simulated");

    // MToon: 0.x keeps each material's shader in materialProperties.
    int mtoon = 0;
    const Value* props = member(&vrm, "materialProperties");
    for (size_t i = 0; props && i < props->ArrayLen(); ++i) mtoon += text(member(element(props, i), "shader")) == "VRM/MToon";
    if (mtoon)
      warn(base + ".materialProperties: " + std::to_string(mtoon) +
           " MToon materials are drawn with their glTF base colour (MToon shading is not drawn)");
  }

  // ---- VRM 1.0: extensions.VRMC_vrm
  void v1(const Value& vrm) {
    const std::string base = "extensions.VRMC_vrm";
    a.version = VrmVersion::V1;
    a.specVersion = text(member(&vrm, "specVersion"));
    const Value* meta = member(&vrm, "meta");
    a.title = text(member(meta, "name"));
    const Value* authors = member(meta, "authors");
    for (size_t i = 0; authors && i < authors->ArrayLen(); ++i)
      if (std::string au = text(element(authors, i)); !au.empty()) a.author += (a.author.empty() ? "" : ", ") + au;
    a.licence = text(member(meta, "licenseUrl"));

    const Value* bones = member(member(&vrm, "humanoid"), "humanBones");
    const std::string hb = base + ".humanoid.humanBones";
    if (!bones || !bones->IsObject()) warn(hb + ": missing or not an object (no humanoid bone map)");
    const auto& known = bones1();
    for (const std::string& key : bones ? bones->Keys() : std::vector<std::string>{}) {
      const std::string place = hb + "." + key;
      const bool ok = std::find(known.begin(), known.end(), key) != known.end();
      if (!ok) warn(place + ": \"" + key + "\" is not a VRM 1.0 humanoid bone (ignored)");
      const int n = node(member(&bones->Get(key), "node"), place + ".node");
      if (ok && n >= 0) addBone(key, n, place);
    }
    finishBones(base + ".humanoid");
  }

  // ---- VRMC_springBone (VRM 1.0's spring bones, its own extension)
  void springs(const Value& sb) {
    const std::string base = "extensions.VRMC_springBone";
    const Value* list = member(&sb, "springs");
    std::set<int> moved;
    for (size_t i = 0; list && i < list->ArrayLen(); ++i) {
      ++a.springChains;
      const Value* joints = member(element(list, i), "joints");
      for (size_t k = 0; joints && k < joints->ArrayLen(); ++k) {
        const int n = node(member(element(joints, k), "node"),
                           base + ".springs[" + std::to_string(i) + "].joints[" + std::to_string(k) + "].node");
        if (n >= 0) moved.insert(n);
      }
    }
    a.springJoints = static_cast<int>(moved.size());
    const Value* colliders = member(&sb, "colliders");
    for (size_t i = 0; colliders && i < colliders->ArrayLen(); ++i) {
      ++a.colliders;
      node(member(element(colliders, i), "node"), base + ".colliders[" + std::to_string(i) + "].node");
    }
    if (a.springChains)
      notSimulated(base + ": " + std::to_string(a.springChains) + " springs (" + std::to_string(a.springJoints) +
                   " joints) and " + std::to_string(a.colliders) + " colliders: spring bone chains are not simulated");
  }

  // ---- VRMC_node_constraint, on nodes
  void constraints() {
    std::map<std::string, int> kinds;
    std::string where;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      auto it = g.nodes[i].extensions.find("VRMC_node_constraint");
      if (it == g.nodes[i].extensions.end()) continue;
      const std::string place = "nodes[" + std::to_string(i) + "].extensions.VRMC_node_constraint.constraint";
      const Value* c = member(&it->second, "constraint");
      const char* kind = nullptr;
      for (const char* k : {"roll", "aim", "rotation"})
        if (member(c, k)) kind = k;
      if (!kind) {
        warn(place + ": no roll, aim or rotation constraint (ignored)");
        continue;
      }
      node(member(member(c, kind), "source"), place + "." + kind + ".source");
      ++kinds[kind];
      ++a.constraints;
      if (a.constraints <= 4) where += (where.empty() ? "" : ", ") + std::string("nodes[") + std::to_string(i) + "]";
    }
    if (!a.constraints) return;
    std::string list;
    for (const auto& [k, n] : kinds) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + k;
    notSimulated("VRMC_node_constraint: " + std::to_string(a.constraints) + " node constraints (" + list + "; " + where +
                 (a.constraints > 4 ? ", ..." : "") + ") are not simulated");
  }

  void mtoon1() {
    int n = 0;
    for (const auto& m : g.materials) n += m.extensions.count("VRMC_materials_mtoon") > 0;
    if (n)
      warn("materials: " + std::to_string(n) +
           " VRMC_materials_mtoon materials are drawn with their glTF base colour (MToon shading is not drawn)");
  }

  void notSimulated(const std::string& line) {
    a.notSimulated.push_back(line);
    warn(line);
  }

  void run() {
    const auto v0it = g.extensions.find("VRM"), v1it = g.extensions.find("VRMC_vrm");
    if (v1it != g.extensions.end()) {
      if (v0it != g.extensions.end()) warn("extensions: both VRM (0.x) and VRMC_vrm (1.0); the 1.0 data is read");
      if (v1it->second.IsObject()) v1(v1it->second);
      else warn("extensions.VRMC_vrm: is not an object (ignored)");
    } else if (v0it != g.extensions.end()) {
      if (v0it->second.IsObject()) v0(v0it->second);
      else warn("extensions.VRM: is not an object (ignored)");
    }
    if (auto it = g.extensions.find("VRMC_springBone"); it != g.extensions.end() && a.springChains == 0)
      springs(it->second);
    constraints();
    mtoon1();
  }
};

}  // namespace

const std::vector<std::string>& vrmExtensions() {
  static const std::vector<std::string> names = {"VRM", "VRMC_vrm", "VRMC_springBone", "VRMC_node_constraint",
                                                 "VRMC_materials_mtoon"};
  return names;
}

const std::vector<std::string>& vrmHumanBoneNames() { return bones1(); }

void readVrm(const tinygltf::Model& g, const std::string& file, Model& model, Warnings& warnings) {
  model.avatar = Avatar{};
  Reader{g, file, model, warnings}.run();
}

}  // namespace skin::gltf
