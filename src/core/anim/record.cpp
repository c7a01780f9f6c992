#include "core/anim/record.h"

#include <nlohmann/json.hpp>
#include <set>

#include "core/anim/sample.h"

namespace skin {

std::vector<int> skinJoints(const Model& m) {
  std::set<int> s;
  for (const auto& skin : m.skins) s.insert(skin.joints.begin(), skin.joints.end());
  return {s.begin(), s.end()};
}

void setKey(const Model& model, const Pose& pose, float time, Animation& clip, ChannelMask mask,
            Interpolation interpolation) {
  for (int j : skinJoints(model)) keyJoint(clip, pose, j, time, mask, interpolation);
}

std::string keysToJson(const Model& model, const Animation& clip) {
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  for (float t : keyTimes(clip)) {
    Pose p = restPose(model);
    applyAnimation(model, clip, t, p);
    nlohmann::ordered_json js = nlohmann::ordered_json::object();
    for (int j : skinJoints(model)) {
      const Trs& trs = p.local[j];
      const std::string name = model.nodes[j].name.empty() ? "node" + std::to_string(j) : model.nodes[j].name;
      js[name] = {{"translation", {trs.translation.x, trs.translation.y, trs.translation.z}},
                  {"rotation", {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w}},
                  {"scale", {trs.scale.x, trs.scale.y, trs.scale.z}}};
    }
    keys.push_back({{"time", t}, {"joints", js}});
  }
  return nlohmann::ordered_json{{"skinlabPoseSequence", 1}, {"name", clip.name}, {"keys", keys}}.dump(2) + "\n";
}

}  // namespace skin
