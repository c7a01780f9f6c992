#include "core/rig/pose_file.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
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

}  // namespace

std::string poseToJson(const Model& m, const Pose& pose) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  for (int n : skinJoints(m)) {
    const Trs& t = pose.local[n];
    joints[jointName(m, n)] = {{"translation", {t.translation.x, t.translation.y, t.translation.z}},
                               {"rotation", {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w}},
                               {"scale", {t.scale.x, t.scale.y, t.scale.z}}};
  }
  nlohmann::ordered_json doc = {{"skinlabPose", 1}, {"model", fileNameOf(m.path)}, {"joints", joints}};
  return doc.dump(2) + "\n";
}

Status savePose(const Model& m, const Pose& pose, const std::string& path) {
  return writeFileAtomic(path, poseToJson(m, pose));
}

Status poseFromJson(const Model& m, const std::string& text, const std::string& where, Pose& pose, Warnings& warnings) {
  auto doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Error{where + ": not a JSON object"};
  if (!doc.contains("joints") || !doc["joints"].is_object()) return Error{where + ": no \"joints\" object"};
  std::map<std::string, int> byName;
  for (int n : skinJoints(m)) byName[jointName(m, n)] = n;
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

Status loadPose(const Model& m, const std::string& path, Pose& pose, Warnings& warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open"};
  std::stringstream ss;
  ss << in.rdbuf();
  return poseFromJson(m, ss.str(), fileNameOf(path), pose, warnings);
}

}  // namespace skin
