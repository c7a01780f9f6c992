#include "core/rig/pose_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "core/mesh/obj_writer.h"
#include "core/util/text.h"

namespace skin {
namespace {

std::string jointName(const Model& m, int node) {
  return m.nodes[node].name.empty() ? "node" + std::to_string(node) : m.nodes[node].name;
}

std::set<int> skinJoints(const Model& m) {
  std::set<int> out;
  for (const auto& s : m.skins) out.insert(s.joints.begin(), s.joints.end());
  return out;
}

bool numbers(const nlohmann::json& v, size_t n, float* out) {
  if (!v.is_array() || v.size() != n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (!v[i].is_number()) return false;
    out[i] = v[i].get<float>();
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

bool number(const nlohmann::json& v, float& out) {
  if (!v.is_number()) return false;
  out = v.get<float>();
  return std::isfinite(out);
}

const char* kindName(LimitKind k) {
  switch (k) {
    case LimitKind::Hinge: return "hinge";
    case LimitKind::Cone: return "cone";
    case LimitKind::None: break;
  }
  return "none";
}

nlohmann::ordered_json limitToJson(const JointLimit& l) {
  nlohmann::ordered_json j = {{"type", kindName(l.kind)}};
  if (l.kind == LimitKind::None) return j;
  j["axis"] = {l.axis.x, l.axis.y, l.axis.z};
  if (l.kind == LimitKind::Hinge) {
    j["min"] = l.minAngle;
    j["max"] = l.maxAngle;
  } else {
    j["swing"] = l.swing;
    j["twist"] = {l.minTwist, l.maxTwist};
  }
  return j;
}

// A limit from its JSON, or why not.
Result<JointLimit> limitFromJson(const nlohmann::json& v) {
  if (!v.is_object()) return Error{"an object expected"};
  if (!v.contains("type") || !v["type"].is_string()) return Error{"no \"type\" (\"hinge\", \"cone\" or \"none\")"};
  const std::string type = v["type"].get<std::string>();
  if (type == "none") return JointLimit{};
  if (type != "hinge" && type != "cone") return Error{"type \"" + type + "\" is none of \"hinge\", \"cone\", \"none\""};
  float axis[3], range[2];
  if (!v.contains("axis") || !numbers(v["axis"], 3, axis)) return Error{"axis: 3 finite numbers expected"};
  JointLimit l;
  if (type == "hinge") {
    if (!v.contains("min") || !number(v["min"], range[0])) return Error{"min: a finite number (radians) expected"};
    if (!v.contains("max") || !number(v["max"], range[1])) return Error{"max: a finite number (radians) expected"};
    l = JointLimit::hinge(glm::vec3(axis[0], axis[1], axis[2]), range[0], range[1]);
  } else {
    float swing;
    if (!v.contains("swing") || !number(v["swing"], swing)) return Error{"swing: a finite number (radians) expected"};
    if (!v.contains("twist") || !numbers(v["twist"], 2, range)) return Error{"twist: 2 finite numbers (min, max, radians) expected"};
    l = JointLimit::cone(glm::vec3(axis[0], axis[1], axis[2]), swing, range[0], range[1]);
  }
  // The axis is checked as written (the constructors would turn a zero axis into a default one).
  JointLimit written = l;
  written.axis = glm::vec3(axis[0], axis[1], axis[2]);
  if (auto why = invalidLimit(written)) return Error{*why};
  return l;
}

nlohmann::ordered_json jointsToJson(const Model& m, const Pose& pose) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  for (int n : skinJoints(m)) {
    const Trs& t = pose.local[n];
    joints[jointName(m, n)] = {{"translation", {t.translation.x, t.translation.y, t.translation.z}},
                               {"rotation", {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w}},
                               {"scale", {t.scale.x, t.scale.y, t.scale.z}}};
  }
  return joints;
}

std::string dump(const Model& m, const nlohmann::ordered_json& joints, const nlohmann::ordered_json* ik) {
  nlohmann::ordered_json doc = {{"skinlabPose", 1}, {"model", fileNameOf(m.path)}, {"joints", joints}};
  if (ik) doc["ik"] = *ik;
  return doc.dump(2) + "\n";
}

std::map<std::string, int> jointsByName(const Model& m) {
  std::map<std::string, int> byName;
  for (int n : skinJoints(m)) byName[jointName(m, n)] = n;
  return byName;
}

// The pose part of a parsed file onto `pose`: all or nothing.
Status jointsFromJson(const Model& m, const nlohmann::json& doc, const std::string& where, Pose& pose, Warnings& warnings) {
  if (!doc.contains("joints") || !doc["joints"].is_object()) return Error{where + ": no \"joints\" object"};
  const std::map<std::string, int> byName = jointsByName(m);
  Pose next = pose;
  for (auto& [name, v] : doc["joints"].items()) {
    const std::string w = where + ": joints." + name;
    auto it = byName.find(name);
    if (it == byName.end()) {
      warnings.add(w + ": the model has no joint of that name (ignored)");
      continue;
    }
    Trs t = next.local[it->second];
    float f[4];
    if (v.contains("translation")) {
      if (!numbers(v["translation"], 3, f)) return Error{w + ".translation: 3 finite numbers expected"};
      t.translation = glm::vec3(f[0], f[1], f[2]);
    }
    if (v.contains("rotation")) {
      if (!numbers(v["rotation"], 4, f)) return Error{w + ".rotation: 4 finite numbers (x, y, z, w) expected"};
      t.rotation = glm::quat(f[3], f[0], f[1], f[2]);
    }
    if (v.contains("scale")) {
      if (!numbers(v["scale"], 3, f)) return Error{w + ".scale: 3 finite numbers expected"};
      t.scale = glm::vec3(f[0], f[1], f[2]);
    }
    setLocal(next, it->second, t);
  }
  pose = std::move(next);  // all or nothing: a bad entry leaves the pose as it was
  return Ok{};
}

// The "ik" part over `ik`: every bad entry a warning, never a failure.
void ikFromJson(const Model& m, const nlohmann::json& doc, const std::string& where, IkSetup& ik, Warnings& warnings) {
  if (!doc.contains("ik")) return;
  const nlohmann::json& v = doc["ik"];
  if (!v.is_object()) {
    warnings.add(where + ": ik: an object expected (ignored)");
    return;
  }
  const std::map<std::string, int> byName = jointsByName(m);
  auto section = [&](const char* key, auto apply) {
    if (!v.contains(key)) return;
    if (!v[key].is_object()) {
      warnings.add(where + ": ik." + key + ": an object by joint name expected (ignored)");
      return;
    }
    for (auto& [name, entry] : v[key].items()) {
      const std::string w = where + ": ik." + key + "." + name;
      auto it = byName.find(name);
      if (it == byName.end()) {
        warnings.add(w + ": the model has no joint of that name (ignored)");
        continue;
      }
      if (auto why = apply(it->second, entry)) warnings.add(w + ": " + *why + " (ignored)");
    }
  };
  section("limits", [&](int node, const nlohmann::json& entry) -> std::optional<std::string> {
    auto limit = limitFromJson(entry);
    if (!limit) return limit.error().message;
    ik.limits.set(node, *limit);
    return std::nullopt;
  });
  section("poles", [&](int node, const nlohmann::json& entry) -> std::optional<std::string> {
    float p[3];
    if (!numbers(entry, 3, p)) return "3 finite numbers (a world position) expected";
    ik.poles[node] = glm::vec3(p[0], p[1], p[2]);
    return std::nullopt;
  });
}

Result<nlohmann::json> parse(const std::string& text, const std::string& where) {
  auto doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Error{where + ": not a JSON object"};
  return doc;
}

Result<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open"};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string poseToJson(const Model& m, const Pose& pose) { return dump(m, jointsToJson(m, pose), nullptr); }

std::string poseToJson(const Model& m, const Pose& pose, const IkSetup& ik) {
  const std::set<int> joints = skinJoints(m);
  nlohmann::ordered_json limits = nlohmann::ordered_json::object(), poles = nlohmann::ordered_json::object();
  for (const auto& [node, limit] : ik.limits.entries())
    if (joints.count(node)) limits[jointName(m, node)] = limitToJson(limit);
  for (const auto& [node, p] : ik.poles)
    if (joints.count(node)) poles[jointName(m, node)] = {p.x, p.y, p.z};
  const nlohmann::ordered_json section = {{"limits", limits}, {"poles", poles}};
  return dump(m, jointsToJson(m, pose), &section);
}

Status savePose(const Model& m, const Pose& pose, const IkSetup& ik, const std::string& path) {
  return writeFileAtomic(path, poseToJson(m, pose, ik));
}

Status poseFromJson(const Model& m, const std::string& text, const std::string& where, Pose& pose, IkSetup& ik,
                    Warnings& warnings) {
  auto doc = parse(text, where);
  if (!doc) return doc.error();
  Warnings found;
  if (Status st = jointsFromJson(m, *doc, where, pose, found); !st) return st;
  IkSetup next = ik;
  ikFromJson(m, *doc, where, next, found);
  ik = std::move(next);
  warnings.items.insert(warnings.items.end(), found.items.begin(), found.items.end());
  return Ok{};
}

Status loadPose(const Model& m, const std::string& path, Pose& pose, IkSetup& ik, Warnings& warnings) {
  auto text = readFile(path);
  if (!text) return text.error();
  return poseFromJson(m, *text, fileNameOf(path), pose, ik, warnings);
}

Status savePose(const Model& m, const Pose& pose, const std::string& path) {
  return writeFileAtomic(path, poseToJson(m, pose));
}

Status poseFromJson(const Model& m, const std::string& text, const std::string& where, Pose& pose, Warnings& warnings) {
  auto doc = parse(text, where);
  if (!doc) return doc.error();
  return jointsFromJson(m, *doc, where, pose, warnings);
}

Status loadPose(const Model& m, const std::string& path, Pose& pose, Warnings& warnings) {
  auto text = readFile(path);
  if (!text) return text.error();
  return poseFromJson(m, *text, fileNameOf(path), pose, warnings);
}

}  // namespace skin
