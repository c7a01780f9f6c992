// The inspector's Avatar section, for VRM files: who made it, its humanoid bone map, and what
// skinlab leaves out (spring bones, node constraints), so that a still ponytail is not mistaken
// for a bug.
#include <imgui.h>

#include "app/panels/panels.h"

namespace skin::app::ui {

void avatarSection(ViewerState& s) {
  const Avatar& a = s.doc.model.avatar;
  ImGui::Text("%s%s", vrmVersionName(a.version), a.specVersion.empty() ? "" : (" (specVersion " + a.specVersion + ")").c_str());
  if (!a.title.empty()) ImGui::TextWrapped("Title: %s", a.title.c_str());
  if (!a.author.empty()) ImGui::TextWrapped("Author: %s", a.author.c_str());
  if (!a.licence.empty()) ImGui::TextWrapped("Licence: %s", a.licence.c_str());
  ImGui::Text("%zu humanoid bones", a.humanBones.size());
  const glm::vec3 f = s.facing.front;
  ImGui::TextDisabled("faces (%.2f, %.2f, %.2f), from its %s", f.x, f.y, f.z,
                      s.facing.source == FacingSource::HumanoidBones ? "humanoid bones" : "VRM version's convention");
  if (a.springChains) ImGui::Text("%d spring chains (%d joints), %d colliders", a.springChains, a.springJoints, a.colliders);
  if (a.constraints) ImGui::Text("%d node constraints", a.constraints);
  if (a.springChains || a.constraints)
    ImGui::TextWrapped("Not simulated: spring bones and constraints keep the pose they are given (rest or the clip's).");
  if (!a.humanBones.empty() && ImGui::TreeNode("humanoid", "Bone map")) {
    for (const auto& b : a.humanBones) {
      ImGui::PushID(b.node);
      if (ImGui::Selectable(b.name.c_str(), s.selected == b.node)) select(s, b.node);
      ImGui::PopID();
      ImGui::SameLine(ImGui::GetFontSize() * 11.0f);
      ImGui::TextDisabled("%s", nodeName(s.doc.model, b.node).c_str());
    }
    ImGui::TreePop();
  }
}

}  // namespace skin::app::ui
