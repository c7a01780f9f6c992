#include "core/motion/joint_map.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/mesh/obj_writer.h"
#include "core/motion/humanoid.h"
#include "core/util/text.h"

namespace skin {

JointMap autoMap(const Model& source, const Model& target, int targetSkin) {
  const HumanoidMatch s = matchHumanoid(source), t = matchHumanoid(target, targetSkin);
  JointMap map;
  const auto& bones = humanoidBones();
  for (size_t b = 0; b < bones.size(); ++b) {
    if (s.node[b] < 0 || t.node[b] < 0) continue;
    map.entries.push_back({bones[b].name, source.nodes[s.node[b]].name, target.nodes[t.node[b]].name,
                           std::min(s.confidence[b], t.confidence[b])});
  }
  return map;
}

namespace {

// A JSON value as a name: a string, or "" for null (an override that unmaps).
bool nameOf(const nlohmann::json& v, std::string& out) {
  if (v.is_null()) return out.clear(), true;
  if (!v.is_string()) return false;
  out = v.get<std::string>();
  return true;
}

}  // namespace

Result<JointMap> parseJointMap(const std::string& text, const std::string& name) {
  auto doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) return Error{name + ": not valid JSON"};
  if (!doc.is_object()) return Error{name + ": a joint map is a JSON object"};
  JointMap map;
  const bool structured = doc.contains("joints") || doc.contains("pairs") || doc.contains("skinlabJointMap");
  auto readPairs = [&](const nlohmann::json& pairs, const std::string& where) -> Status {
    for (auto& [source, v] : pairs.items()) {
      JointMapEntry e;
      e.source = source;
      if (!nameOf(v, e.target)) return Error{name + ": " + where + "\"" + source + "\": the target must be a joint name (a string)"};
      map.entries.push_back(e);
    }
    return Ok{};
  };
  if (!structured) {
    if (Status s = readPairs(doc, ""); !s) return s.error();
    return map;
  }
  if (doc.contains("joints")) {
    const auto& joints = doc["joints"];
    if (!joints.is_array()) return Error{name + ": \"joints\" must be an array of {bone, source, target}"};
    for (size_t i = 0; i < joints.size(); ++i) {
      const std::string where = name + ": joints[" + std::to_string(i) + "]";
      const auto& j = joints[i];
      if (!j.is_object()) return Error{where + ": expected an object with bone, source and target"};
      JointMapEntry e;
      for (const char* key : {"bone", "source", "target"}) {
        if (!j.contains(key)) continue;
        std::string& field = key[0] == 'b' ? e.bone : key[0] == 's' ? e.source : e.target;
        if (!nameOf(j[key], field)) return Error{where + "." + key + ": expected a string"};
      }
      if (!j.contains("target")) return Error{where + ": no \"target\" (use \"\" to leave a bone unmapped)"};
      if (e.bone.empty() && e.source.empty()) return Error{where + ": needs a \"bone\" or a \"source\""};
      if (!e.bone.empty() && humanoidBoneIndex(e.bone) < 0)
        return Error{where + ".bone: '" + e.bone + "' is not a humanoid bone (hips, spine, chest, upperChest, neck, head, "
                     "leftShoulder, leftUpperArm, leftLowerArm, leftHand, leftUpperLeg, leftLowerLeg, leftFoot, leftToes, right...)"};
      if (j.contains("confidence")) {
        if (!j["confidence"].is_number() || !std::isfinite(j["confidence"].get<double>()))
          return Error{where + ".confidence: expected a number"};
        e.confidence = j["confidence"].get<float>();
      }
      map.entries.push_back(e);
    }
  }
  if (doc.contains("pairs")) {
    if (!doc["pairs"].is_object()) return Error{name + ": \"pairs\" must be an object of source: target names"};
    if (Status s = readPairs(doc["pairs"], "pairs."); !s) return s.error();
  }
  return map;
}

Result<JointMap> readJointMap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the joint map"};
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Error{path + ": cannot read the joint map"};
  return parseJointMap(ss.str(), fileNameOf(path));
}

std::string jointMapToJson(const JointMap& map) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const JointMapEntry& e : map.entries) {
    nlohmann::ordered_json j;
    if (!e.bone.empty()) j["bone"] = e.bone;
    j["source"] = e.source;
    j["target"] = e.target;
    j["confidence"] = std::round(e.confidence * 1000.0) / 1000.0;
    joints.push_back(j);
  }
  nlohmann::ordered_json doc = {{"skinlabJointMap", 1}, {"joints", joints}};
  return doc.dump(2) + "\n";
}

Status writeJointMap(const JointMap& map, const std::string& path) { return writeFileAtomic(path, jointMapToJson(map)); }

JointMap overrideJointMap(const JointMap& automatic, const JointMap& overrides) {
  JointMap out = automatic;
  for (JointMapEntry o : overrides.entries) {
    if (o.source.empty())
      for (const JointMapEntry& a : automatic.entries)
        if (a.bone == o.bone) o.source = a.source;
    std::erase_if(out.entries, [&](const JointMapEntry& e) {
      return (!o.bone.empty() && e.bone == o.bone) || (!o.source.empty() && e.source == o.source) ||
             (!o.target.empty() && e.target == o.target);
    });
    if (!o.source.empty() && !o.target.empty()) out.entries.push_back(o);
  }
  return out;
}

int findJointNode(const Model& model, const std::string& name) {
  int any = -1;
  for (const Skin& s : model.skins)
    for (int j : s.joints)
      if (j >= 0 && j < static_cast<int>(model.nodes.size()) && model.nodes[j].name == name) return j;
  for (size_t n = 0; n < model.nodes.size() && any < 0; ++n)
    if (model.nodes[n].name == name) any = static_cast<int>(n);
  return any;
}

Status validateJointMap(const JointMap& map, const Model& source, const Model& target, const std::string& where) {
  std::vector<std::string> unknownSource, unknownTarget, problems;
  std::map<std::string, int> targets;
  for (const JointMapEntry& e : map.entries) {
    if (!e.bone.empty() && humanoidBoneIndex(e.bone) < 0) problems.push_back("'" + e.bone + "' is not a humanoid bone");
    if (findJointNode(source, e.source) < 0) unknownSource.push_back("'" + e.source + "'");
    if (findJointNode(target, e.target) < 0) unknownTarget.push_back("'" + e.target + "'");
    if (++targets[e.target] == 2) problems.push_back("target '" + e.target + "' is driven by more than one source joint");
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
  };
  auto named = [](const Model& m) { return m.path.empty() ? std::string() : " (" + fileNameOf(m.path) + ")"; };
  if (!unknownSource.empty())
    problems.push_back("the source" + named(source) + " has no joint " + list(unknownSource));
  if (!unknownTarget.empty())
    problems.push_back("the target" + named(target) + " has no joint " + list(unknownTarget));
  if (problems.empty()) return Ok{};
  return Error{where + ": " + list(problems)};
}

}  // namespace skin
