// The question at start-up when an earlier session left autosaved weights: open a copy,
// delete it, or decide later.
#include <imgui.h>

#include "app/panels/panels.h"

namespace skin::app::ui {

void recoveryPopup(ViewerState& s, UiState& ui, std::vector<Recovery>& recoveries,
                   const std::function<void(const std::string&)>& open) {
  const bool anyOpen = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (ui.offerRecovery && !anyOpen && s.error.empty()) {
    ImGui::OpenPopup("Recover unsaved weights?");
    ui.offerRecovery = false;
  }
  if (!ImGui::BeginPopupModal("Recover unsaved weights?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.prompt = "recover";
  ImGui::Text("An earlier session left weight edits that were never saved:");
  for (size_t i = 0; i < recoveries.size(); ++i) {
    const Recovery r = recoveries[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::BulletText("%s (autosaved %s)", r.source.empty() ? "the built-in rig" : r.source.c_str(), r.saved.c_str());
    if (ImGui::Button("Open it")) {
      // The copy opens as the document; Save As puts it where it belongs.
      open(r.copy);
      s.info = "Recovered weights: use File > Save As to keep them";
      ImGui::CloseCurrentPopup();
    }
    rememberWidget(ui, "recover-open");
    ImGui::SameLine();
    if (ImGui::Button("Delete it")) {
      removeRecovery(r);
      recoveries.erase(recoveries.begin() + static_cast<long>(i));
      if (recoveries.empty()) ImGui::CloseCurrentPopup();
      ImGui::PopID();
      break;
    }
    rememberWidget(ui, "recover-delete");
    ImGui::PopID();
  }
  if (ImGui::Button("Later")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace skin::app::ui
