// The status bar: model, counts, method, frame time, and the last message.
#include <imgui.h>

#include "app/panels/panels.h"

namespace skin::app::ui {

void statusBar(ViewerState& s, glm::vec2 pos, glm::vec2 size) {
  ImGui::SetNextWindowPos(ImVec2(pos.x, pos.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(size.x, size.y), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 2));
  if (ImGui::Begin("##status", nullptr, flags)) {
    std::string method;
    for (Method m : shownMethods(s.view)) method += (method.empty() ? "" : " | ") + m->shortName;
    if (s.view.difference)
      method += ", difference " + s.view.differencePair.first->shortName + "-" + s.view.differencePair.second->shortName;
    // The frame's work, not a rate: the viewer draws on demand, so frames per second would
    // count the waits between them.
    ImGui::Text("%s   %zu vertices   %zu joints   %s   frame %.1f ms%s", s.displayName.c_str(), s.vertexCount,
                s.joints.size(), method.c_str(), s.frameMs,
                s.weightsModified ? "   weights edited" : s.poseEditsUnsaved ? "   pose edited" : "");
    if (!s.autosaveNote.empty() && s.weightsModified) {
      ImGui::SameLine();
      ImGui::TextDisabled("   (%s)", s.autosaveNote.c_str());
    }
    if (!s.info.empty()) {
      ImGui::SameLine();
      ImGui::TextDisabled("   %s", s.info.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace skin::app::ui
