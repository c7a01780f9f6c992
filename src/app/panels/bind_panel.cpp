// "Bind to skin" in the inspector: the selected node's unskinned mesh gets a skin of the file,
// with weights from an automatic method, through the `bind` action (a worker thread, one undo
// step). The rows stay the same whatever is selected, so nothing below moves.
#include <imgui.h>

#include <algorithm>

#include "app/actions.h"
#include "app/binding.h"
#include "app/panels/panels.h"
#include "core/weights/methods.h"

namespace skin::app::ui {

void bindSection(ViewerState& s, UiState& ui) {
  const Model& m = s.doc.model;
  const int n = s.selected;
  const bool can = bindable(s, n);
  const float em = ImGui::GetFontSize() / 13.0f;
  if (can) {
    ImGui::TextWrapped("%s draws a mesh without a skin.", nodeName(m, n).c_str());
  } else if (n >= 0 && m.nodes[n].mesh >= 0 && m.nodes[n].skin >= 0) {
    ImGui::TextDisabled("%s is skinned (skin %d).", nodeName(m, n).c_str(), m.nodes[n].skin);
  } else {
    ImGui::TextDisabled(m.skins.empty() ? "The model has no skin to bind to." : "Select a mesh node without a skin.");
  }
  if (!s.bindNotes.empty() && ImGui::IsItemHovered()) {
    std::string notes;
    for (const auto& note : s.bindNotes) notes += (notes.empty() ? "" : "\n") + note;
    ImGui::SetTooltip("%s", notes.c_str());
  }
  const int skins = static_cast<int>(m.skins.size());
  ui.bindSkin = std::clamp(ui.bindSkin, 0, std::max(skins - 1, 0));
  const auto& methods = weights::autoWeightsMethods();
  if (ui.bindMethod < 0)
    for (size_t k = 0; k < methods.size(); ++k)
      if (methods[k].id == "heat") ui.bindMethod = static_cast<int>(k);
  ui.bindMethod = std::clamp(ui.bindMethod, 0, static_cast<int>(methods.size()) - 1);
  auto skinLabel = [&](int k) {
    if (k >= skins) return std::string("none");
    const Skin& skin = m.skins[k];
    return std::to_string(k) + (skin.name.empty() ? "" : " " + skin.name) + " (" + std::to_string(skin.joints.size()) +
           " joints)";
  };
  ImGui::BeginDisabled(!can || s.bindJob != nullptr);
  if (ImGui::BeginCombo("Skin##bind", skinLabel(ui.bindSkin).c_str())) {
    for (int k = 0; k < skins; ++k)
      if (ImGui::Selectable(skinLabel(k).c_str(), k == ui.bindSkin)) ui.bindSkin = k;
    ImGui::EndCombo();
  }
  ImGui::EndDisabled();
  if (const BindJob* job = s.bindJob.get()) {
    ImGui::ProgressBar(job->progress(), ImVec2(-80 * em, 0), ("Binding (" + job->request().method + ")...").c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel##bind")) cancelBind(s);
    return;
  }
  ImGui::BeginDisabled(!can);
  ImGui::SetNextItemWidth(150 * em);
  if (ImGui::BeginCombo("##bindmethod", methods[ui.bindMethod].label.c_str())) {
    for (int k = 0; k < static_cast<int>(methods.size()); ++k)
      if (ImGui::Selectable(methods[k].label.c_str(), k == ui.bindMethod)) ui.bindMethod = k;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", methods[ui.bindMethod].description.c_str());
  ImGui::SameLine();
  if (ImGui::Button("Bind")) {
    ActionContext c{s, ui, nullptr};
    const std::string arg = nodeName(m, n) + " " + std::to_string(ui.bindSkin) + " " + methods[ui.bindMethod].id;
    if (Status st = requestAction(c, "bind", arg); !st) s.error = st.error().message;
  }
  rememberWidget(ui, "bind");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Bakes the node's transform into the mesh (the bind pose is what you see at rest)\n"
                      "and gives it weights from the skin's bones; one undo step. Then paint on it.");
  ImGui::EndDisabled();
}

}  // namespace skin::app::ui
