// The Motion section of the inspector: import a BVH capture onto the rig, the joint map (each
// rig joint, the motion joint driving it, the humanoid bone and how sure the automatic map was;
// any entry changed from its combo), the map as a file, and the retarget's quality report.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/motion_import.h"
#include "app/panels/panels.h"

namespace skin::app::ui {
namespace {

void report(ViewerState& s, const Status& st) {
  if (!st) s.error = st.error().message;
}

const JointMapEntry* entryFor(const JointMap& map, const std::string& target) {
  for (const auto& e : map.entries)
    if (e.target == target) return &e;
  return nullptr;
}

void mapTable(ViewerState& s, UiState& ui, MotionImport& m) {
  bool& showUnmapped = ui.showUnmappedJoints;
  ImGui::Checkbox("Show unmapped rig joints", &showUnmapped);
  const Model& source = m.source->model;
  const float rows = std::min(12.0f, static_cast<float>(showUnmapped ? s.joints.size() : m.map.entries.size()) + 1.5f);
  if (!ImGui::BeginTable("map", 4, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_ScrollY | ImGuiTableFlags_Resizable,
                         ImVec2(0, rows * ImGui::GetFrameHeightWithSpacing())))
    return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("rig joint");
  ImGui::TableSetupColumn("motion joint");
  ImGui::TableSetupColumn("bone");
  ImGui::TableSetupColumn("conf.", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 2.5f);
  ImGui::TableHeadersRow();
  for (int node : s.joints) {
    const std::string target = nodeName(s.doc.model, node);
    const JointMapEntry* e = entryFor(m.map, target);
    if (!e && !showUnmapped) continue;
    ImGui::PushID(node);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(target.c_str());
    ImGui::TableNextColumn();
    ImGui::SetNextItemWidth(-1);
    const std::string current = e ? e->source : "(rest pose)";
    if (ImGui::BeginCombo("##source", current.c_str())) {
      if (ImGui::Selectable("(rest pose)", !e)) report(s, setMotionMapEntry(s, target, ""));
      for (size_t n = 0; n < source.nodes.size(); ++n) {
        const std::string& name = source.nodes[n].name;
        if (ImGui::Selectable(name.c_str(), e && e->source == name)) report(s, setMotionMapEntry(s, target, name));
      }
      ImGui::EndCombo();
    }
    rememberWidget(ui, "motion-map:" + target);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(e ? e->bone.c_str() : "");
    ImGui::TableNextColumn();
    if (e) ImGui::Text("%.2f", e->confidence);
    ImGui::PopID();
    if (!s.motion) break;  // a change that failed badly dropped the import
  }
  ImGui::EndTable();
}

void reportTable(const RetargetReport& r) {
  if (ImGui::TreeNode("Per joint")) {
    if (ImGui::BeginTable("report", 3, ImGuiTableFlags_BordersInnerH)) {
      ImGui::TableSetupColumn("rig joint");
      ImGui::TableSetupColumn("mean");
      ImGui::TableSetupColumn("max");
      ImGui::TableHeadersRow();
      for (const auto& j : r.joints) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(j.target.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.1f deg", j.meanDeg);
        ImGui::TableNextColumn();
        ImGui::Text("%.1f deg", j.maxDeg);
      }
      ImGui::EndTable();
    }
    ImGui::TreePop();
  }
  if (std::isnan(r.limbMeanDeg)) ImGui::TextDisabled("limb direction error: no limb mapped");
  else ImGui::Text("limb direction error: mean %.1f deg, max %.1f deg", r.limbMeanDeg, r.limbMaxDeg);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Angle between the motion's bone directions and the rig's, over the upper and lower arms and legs.");
  if (std::isnan(r.footSkating)) ImGui::TextDisabled("foot skating: no planted foot");
  else ImGui::Text("foot skating: %.3f leg lengths per second", r.footSkating);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("How fast the rig's feet slide while the motion's are planted (the motion's own: %.3f).",
                      r.sourceFootSpeed);
}

}  // namespace

void motionSection(ViewerState& s, UiState& ui) {
  ImGui::BeginDisabled(s.doc.model.skins.empty());
  if (ImGui::Button("Import motion...")) openBrowser(ui, BrowseFor::ImportMotion, ".");
  rememberWidget(ui, "import-motion");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("A BVH capture retargeted onto this rig as a new clip.");
  if (!s.motion) return;
  MotionImport& m = *s.motion;
  const BvhImport& b = *m.source;
  ImGui::TextWrapped("%s: %d frames at %.0f fps; %s", std::filesystem::path(m.path).filename().string().c_str(), b.frames,
                     b.frameTime > 0 ? 1.0 / b.frameTime : 0.0, b.units.assumed.c_str());
  float fps = static_cast<float>(m.options.fps);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  ImGui::DragFloat("Key rate", &fps, 1.0f, 0.0f, 240.0f, fps <= 0 ? "source" : "%.0f fps");
  m.options.fps = std::max(0.0f, fps);
  ImGui::SameLine();
  if (ImGui::Button("Retarget")) report(s, retargetAgain(s));
  if (!s.motion) return;
  mapTable(s, ui, *s.motion);
  if (!s.motion) return;
  if (ImGui::Button("Save map...")) openBrowser(ui, BrowseFor::SaveJointMap, ".");
  ImGui::SameLine();
  if (ImGui::Button("Load map...")) openBrowser(ui, BrowseFor::LoadJointMap, ".");
  if (s.motion->report) reportTable(*s.motion->report);
  for (const auto& n : s.motion->notes) hintText(n.c_str());
}

}  // namespace skin::app::ui
