// libFuzzer target over BVH motion capture files (core/motion): the parser must answer with a
// motion or a message, never crash or hang; what it accepts must be consistent (parents first,
// one value per channel and frame, all finite), and must turn into a model whose rest pose and
// animation are finite at any time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/anim/sample.h"
#include "core/motion/bvh.h"
#include "core/motion/bvh_model.h"
#include "core/rig/pose.h"

namespace {

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto motion = skin::parseBvh(text, "fuzz.bvh");
  if (!motion.ok()) {
    if (motion.error().message.rfind("fuzz.bvh: ", 0) != 0) std::abort();  // messages name the file
    return 0;
  }
  const skin::BvhMotion& m = *motion;
  int columns = 0;
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const skin::BvhJoint& j = m.joints[i];
    if (j.parent >= int(i) || j.parent < -1 || j.channels.size() > 6 || j.firstChannel != columns) std::abort();
    if (j.endSite && (!j.channels.empty() || j.parent < 0)) std::abort();
    if (!std::isfinite(j.offset.x + j.offset.y + j.offset.z)) std::abort();
    columns += int(j.channels.size());
  }
  if (columns != m.channelCount || m.values.size() != size_t(m.frames) * size_t(m.channelCount)) std::abort();
  for (float v : m.values)
    if (!std::isfinite(v)) std::abort();
  if (!(m.frameTime > 0) || !std::isfinite(m.frameTime)) std::abort();

  skin::Warnings warnings;
  auto imported = skin::bvhToModel(m, "/memory/fuzz.bvh", 0.0, warnings);
  if (!imported.ok()) return 0;
  const skin::Model& model = imported->model;
  if (model.nodes.size() != m.joints.size() || model.skins.size() != 1) std::abort();
  skin::Pose pose = skin::restPose(model);
  for (const glm::mat4& w : skin::worldTransforms(model, pose))
    if (!finite(w)) std::abort();
  for (const skin::Animation& a : model.animations)
    for (float t : {a.start, 0.5f * (a.start + a.end), a.end}) {
      skin::applyAnimation(model, a, t, pose);
      for (const skin::Trs& l : pose.local)
        if (!std::isfinite(l.translation.x + l.translation.y + l.translation.z + l.rotation.x + l.rotation.y +
                           l.rotation.z + l.rotation.w))
          std::abort();
      (void)skin::jointMatrices(model, 0, skin::worldTransforms(model, pose));
    }
  return 0;
}
