// The question before Save replaces a model file that changed on disk since it was loaded
// (another program wrote it, a checkout replaced it): overwrite it, save elsewhere, or leave it.
// Nothing is written until it is answered; scripts answer with `command source-changed ...`.
#include <imgui.h>

#include <filesystem>

#include "app/actions.h"
#include "app/panels/panels.h"

namespace skin::app::ui {

void sourceChangedPopup(ViewerState& s, UiState& ui) {
  const char* title = "File changed on disk";
  const bool anyOpen = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (!ui.sourceChanged.target.empty() && !anyOpen && s.error.empty()) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ui.prompt = "source-changed";
  if (ui.sourceChanged.target.empty()) ImGui::CloseCurrentPopup();  // answered elsewhere (a script)
  const std::string name = std::filesystem::path(ui.sourceChanged.target).filename().string();
  ImGui::Text("%s changed on disk since it was loaded.", name.c_str());
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
  ImGui::TextDisabled("Another program wrote it after skinlab read it. Overwrite replaces what is there now with "
                      "this model and its weights; Save As keeps both.");
  ImGui::PopTextWrapPos();
  ActionContext c{s, ui, nullptr};
  auto answer = [&](const char* label, const char* argument, const char* widget, bool also) {
    const bool chosen = ImGui::Button(label) || also;
    rememberWidget(ui, widget);
    if (!chosen) return;
    if (Status st = requestAction(c, "source-changed", argument); !st) s.error = st.error().message;
    ImGui::CloseCurrentPopup();
  };
  answer("Overwrite it", "overwrite", "source-overwrite", false);
  ImGui::SameLine();
  answer("Save As...", "save-as", "source-save-as", false);
  ImGui::SameLine();
  answer("Cancel", "cancel", "source-cancel", ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false));
  ImGui::EndPopup();
}

}  // namespace skin::app::ui
