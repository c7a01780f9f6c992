#include "core/anim/record.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/anim/sample.h"

namespace skin {
namespace {

std::vector<int> joints(const Model& m) {
  std::set<int> s;
  for (const auto& skin : m.skins) s.insert(skin.joints.begin(), skin.joints.end());
  return {s.begin(), s.end()};
}

void insertKey(AnimSampler& s, size_t at, bool replace, const float* v) {
  if (replace) {
    std::copy_n(v, s.width, s.values.begin() + at * s.width);
    return;
  }
  s.values.insert(s.values.begin() + at * s.width, v, v + s.width);
}

}  // namespace

void setKey(const Model& model, const Pose& pose, float time, Animation& a) {
  if (a.channels.empty()) {
    for (int j : joints(model))
      for (AnimPath path : {AnimPath::Translation, AnimPath::Rotation, AnimPath::Scale}) {
        AnimSampler s;
        s.interpolation = Interpolation::Linear;
        s.width = path == AnimPath::Rotation ? 4 : 3;
        a.samplers.push_back(s);
        a.channels.push_back({j, path, static_cast<int>(a.samplers.size()) - 1});
      }
  }
  // Every sampler shares the same key times, so one search serves all.
  const auto& times = a.samplers.front().times;
  auto it = std::lower_bound(times.begin(), times.end(), time - 1e-4f);
  const size_t at = static_cast<size_t>(it - times.begin());
  const bool replace = it != times.end() && std::abs(*it - time) <= 1e-4f;
  for (const auto& c : a.channels) {
    AnimSampler& s = a.samplers[c.sampler];
    const Trs& t = pose.local[c.node];
    float v[4];
    if (c.path == AnimPath::Translation) std::copy_n(&t.translation.x, 3, v);
    else if (c.path == AnimPath::Scale) std::copy_n(&t.scale.x, 3, v);
    else {
      // Keep neighbouring keys on one hemisphere so LINEAR slerp takes the short way.
      glm::quat q = t.rotation;
      if (at > 0) {
        const float* p = &s.values[(at - 1) * 4];
        if (q.x * p[0] + q.y * p[1] + q.z * p[2] + q.w * p[3] < 0) q = -q;
      }
      v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
    }
    insertKey(s, at, replace, v);
    if (!replace) s.times.insert(s.times.begin() + at, time);
    else s.times[at] = time;
  }
  a.start = a.samplers.front().times.front();
  a.end = a.samplers.front().times.back();
}

std::string keysToJson(const Model& model, const Animation& a) {
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  if (!a.samplers.empty()) {
    for (float t : a.samplers.front().times) {
      Pose p = restPose(model);
      applyAnimation(model, a, t, p);
      nlohmann::ordered_json js = nlohmann::ordered_json::object();
      for (int j : joints(model)) {
        const Trs& trs = p.local[j];
        const std::string name = model.nodes[j].name.empty() ? "node" + std::to_string(j) : model.nodes[j].name;
        js[name] = {{"translation", {trs.translation.x, trs.translation.y, trs.translation.z}},
                    {"rotation", {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w}},
                    {"scale", {trs.scale.x, trs.scale.y, trs.scale.z}}};
      }
      keys.push_back({{"time", t}, {"joints", js}});
    }
  }
  return nlohmann::ordered_json{{"skinlabPoseSequence", 1}, {"name", a.name}, {"keys", keys}}.dump(2) + "\n";
}

}  // namespace skin
