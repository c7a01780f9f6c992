// libFuzzer target over the JSON files the program reads besides glTF: pose files (File > Load
// Pose) applied to a small rig, and the viewer's settings. Both get the same bytes; each must
// answer with a value or a message, never crash, and leave nothing non-finite in a pose.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/settings.h"
#include "core/rig/pose.h"
#include "core/rig/pose_file.h"

namespace {

// Three named joints in a chain and one unnamed ("node3"), one skin: what pose files name.
skin::Model makeRig() {
  skin::Model m;
  m.nodes.resize(4);
  const char* names[] = {"Root", "Mid", "Tip", ""};
  for (int i = 0; i < 4; ++i) {
    m.nodes[i].name = names[i];
    m.nodes[i].parent = i - 1;
    if (i < 3) m.nodes[i].children = {i + 1};
    m.nodes[i].rest.translation = glm::vec3(0, i ? 1.0f : 0.0f, 0);
    m.nodeOrder.push_back(i);
  }
  skin::Skin s;
  s.joints = {0, 1, 2, 3};
  s.inverseBind.assign(4, glm::mat4(1));
  m.skins.push_back(s);
  m.path = "/memory/rig.glb";
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const skin::Model rig = makeRig();
  const std::string text(reinterpret_cast<const char*>(data), size);

  skin::Warnings warnings;
  skin::Pose pose = skin::restPose(rig);
  if (skin::poseFromJson(rig, text, "fuzz.pose.json", pose, warnings).ok()) {
    for (const auto& t : pose.local)
      if (!std::isfinite(t.rotation.x + t.rotation.y + t.rotation.z + t.rotation.w) ||
          !std::isfinite(t.translation.x + t.translation.y + t.translation.z) ||
          !std::isfinite(t.scale.x + t.scale.y + t.scale.z))
        std::abort();  // poseFromJson promises finite values
    auto world = skin::worldTransforms(rig, pose);
    (void)skin::jointMatrices(rig, 0, world);
    (void)skin::poseToJson(rig, pose);
  }

  skin::Warnings settingsWarnings;
  skin::app::Settings s = skin::app::settingsFromJson(text, "settings.json", settingsWarnings);
  if (s.windowWidth < 200 || s.windowWidth > 16384 || s.windowHeight < 150 || s.windowHeight > 16384 || s.recentFiles.size() > skin::app::Settings::kMaxRecent ||
      !(s.leftPanelWidth >= 100 && s.leftPanelWidth <= 2000) || !(s.rightPanelWidth >= 100 && s.rightPanelWidth <= 2000))
    std::abort();  // loadSettings promises sane values or the defaults
  s.addRecent("/x.glb");
  return 0;
}
