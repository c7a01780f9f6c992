// The joint tree: the scene's node hierarchy with joints marked and a VRM avatar's humanoid
// bones beside their nodes (secondary text), a search filter (a flat list of the nodes whose name
// or bone matches, case-insensitive), click to select. The selection made in the viewport opens
// its ancestors and scrolls into view.
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "app/actions.h"
#include "app/panels/panels.h"

namespace skin::app::ui {
namespace {

bool containsNoCase(const std::string& hay, const char* needle) {
  std::string h = hay, n = needle;
  for (char& c : h) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return h.find(n) != std::string::npos;
}

// The humanoid bone after a row's label, greyed: drawn over the row (a tree node spans the
// width, so SameLine would put it past the panel's edge) at `labelX` plus the label's width.
void secondaryText(const std::string* bone, const std::string& label, float labelX) {
  if (!bone) return;
  const ImVec2 min = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
  const float x = min.x + labelX + ImGui::CalcTextSize(label.c_str()).x + ImGui::GetFontSize() * 0.7f;
  const float y = min.y + (size.y - ImGui::GetTextLineHeight()) * 0.5f;
  ImGui::GetWindowDrawList()->AddText(ImVec2(x, y), ImGui::GetColorU32(ImGuiCol_TextDisabled), bone->c_str());
}

struct TreeContext {
  ViewerState& s;
  UiState& ui;
  std::set<int> joints;
  std::set<int> openPath;  // ancestors of a selection made elsewhere
};

void nodeRow(TreeContext& t, int node, int depth) {
  const Model& m = t.s.doc.model;
  if (depth > 256) return;  // deeper than any rig; the tree stays usable
  const Node& n = m.nodes[node];
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                             ImGuiTreeNodeFlags_SpanAvailWidth;
  if (n.children.empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
  if (node == t.s.selected) flags |= ImGuiTreeNodeFlags_Selected;
  if (depth < 2) flags |= ImGuiTreeNodeFlags_DefaultOpen;
  if (t.openPath.count(node)) ImGui::SetNextItemOpen(true);
  const bool isJoint = t.joints.count(node) > 0;
  if (!isJoint) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  const std::string label = nodeName(m, node) + (n.mesh >= 0 ? "  [mesh]" : "");
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(node)), flags, "%s", label.c_str());
  if (!isJoint) ImGui::PopStyleColor();
  secondaryText(m.avatar.boneOf(node), label, ImGui::GetTreeNodeToLabelSpacing());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(t.s, node);
  if (ImGui::BeginPopupContextItem()) {  // right click: what a rigger does next with a joint
    if (ImGui::MenuItem("Select")) select(t.s, node);
    if (ImGui::MenuItem("Frame", "F")) {
      select(t.s, node);
      ActionContext c{t.s, t.ui, nullptr};
      requestAction(c, "frame");
    }
    if (ImGui::MenuItem("Reset joint")) {
      select(t.s, node);
      resetJoint(t.s);
    }
    ImGui::EndPopup();
  }
  if (node == t.s.selected && t.ui.scrollTreeToSelection) {
    ImGui::SetScrollHereY(0.4f);
    t.ui.scrollTreeToSelection = false;
  }
  if (open && !n.children.empty()) {
    for (int c : n.children) nodeRow(t, c, depth + 1);
    ImGui::TreePop();
  }
}

}  // namespace

bool jointTreeMatches(const Model& m, int node, const char* filter) {
  if (containsNoCase(nodeName(m, node), filter)) return true;
  const std::string* bone = m.avatar.boneOf(node);
  return bone && containsNoCase(*bone, filter);
}

void jointTreePanel(ViewerState& s, UiState& ui, glm::vec2 pos, glm::vec2 size) {
  ImGui::SetNextWindowPos(ImVec2(pos.x, pos.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(size.x, size.y), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(120, size.y), ImVec2(ImGui::GetIO().DisplaySize.x * 0.4f, size.y));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Joints", nullptr, flags)) {
    ui.leftWidth = ImGui::GetWindowWidth() / ui.uiScale;
    TreeContext t{s, ui, {s.joints.begin(), s.joints.end()}, {}};
    if (s.selected != ui.lastSelected) {
      ui.lastSelected = s.selected;
      ui.scrollTreeToSelection = s.selected >= 0;
      for (int p = s.selected >= 0 ? s.doc.model.nodes[s.selected].parent : -1; p >= 0; p = s.doc.model.nodes[p].parent)
        t.openPath.insert(p);
    }
    const Model& m = s.doc.model;
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##filter", m.avatar.humanBones.empty() ? "Search joints" : "Search joints or humanoid bones",
                             ui.jointFilter, sizeof ui.jointFilter);
    if (m.avatar.humanBones.empty()) ImGui::TextDisabled("%zu joints, %zu nodes", s.joints.size(), m.nodes.size());
    else ImGui::TextDisabled("%zu joints, %zu nodes, %zu humanoid bones", s.joints.size(), m.nodes.size(), m.avatar.humanBones.size());
    ImGui::Separator();
    ImGui::BeginChild("tree");
    if (ui.jointFilter[0]) {
      int shown = 0;
      for (size_t n = 0; n < m.nodes.size(); ++n) {
        const std::string name = nodeName(m, static_cast<int>(n));
        if (!jointTreeMatches(m, static_cast<int>(n), ui.jointFilter)) continue;
        ++shown;
        const bool isJoint = t.joints.count(static_cast<int>(n)) > 0;
        if (!isJoint) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        ImGui::PushID(static_cast<int>(n));
        if (ImGui::Selectable(name.c_str(), s.selected == static_cast<int>(n))) select(s, static_cast<int>(n));
        ImGui::PopID();
        if (!isJoint) ImGui::PopStyleColor();
        secondaryText(m.avatar.boneOf(static_cast<int>(n)), name, 0.0f);
        if (m.nodes[n].parent >= 0 && ImGui::IsItemHovered())
          ImGui::SetTooltip("parent: %s", nodeName(m, m.nodes[n].parent).c_str());
      }
      if (shown == 0) ImGui::TextDisabled("No node matches \"%s\"", ui.jointFilter);
    } else {
      std::vector<int> roots;
      if (m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size())) roots = m.scenes[m.defaultScene].roots;
      else
        for (size_t n = 0; n < m.nodes.size(); ++n)
          if (m.nodes[n].parent < 0) roots.push_back(static_cast<int>(n));
      for (int r : roots) nodeRow(t, r, 0);
    }
    ImGui::EndChild();
  }
  ImGui::End();
}

}  // namespace skin::app::ui
