// The joint tree: the scene's node hierarchy with joints marked and a VRM avatar's humanoid
// bones beside their nodes (secondary text), a search filter (a flat list of the nodes whose name
// or bone matches, case-insensitive), click to select. The selection made in the viewport opens
// its ancestors and scrolls into view. Built for 70-joint characters: expand and collapse all,
// names too long for the panel elided in the middle (the whole name on hover, and a button that
// widens the panel to fit the deepest), a selected row that reads clearly, and per joint an eye
// (shown in the viewport) and a padlock (its weights locked while painting).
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
// Left of `limitX` (screen): what does not fit is cut at a character and marked with dots.
void secondaryText(const std::string* bone, const std::string& label, float labelX, float limitX = 1e30f) {
  if (!bone) return;
  const ImVec2 min = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
  const float x = min.x + labelX + ImGui::CalcTextSize(label.c_str()).x + ImGui::GetFontSize() * 0.7f;
  const float y = min.y + (size.y - ImGui::GetTextLineHeight()) * 0.5f;
  std::string text = *bone;
  while (!text.empty() && x + ImGui::CalcTextSize((text + (text == *bone ? "" : "..")).c_str()).x > limitX) text.pop_back();
  if (text.empty()) return;
  if (text != *bone) text += "..";
  ImGui::GetWindowDrawList()->AddText(ImVec2(x, y), ImGui::GetColorU32(ImGuiCol_TextDisabled), text.c_str());
}

struct TreeContext {
  ViewerState& s;
  UiState& ui;
  std::set<int> joints;
  std::set<int> openPath;  // ancestors of a selection made elsewhere
  int skin = -1;           // the active skin, whose joints the padlocks lock
};

// The row's label: the node's name, "[mesh]" after a mesh's.
std::string rowLabel(const Model& m, int node) { return nodeName(m, node) + (m.nodes[node].mesh >= 0 ? "  [mesh]" : ""); }

// The two icons' width at the right of a joint's row.
float iconWidth() { return ImGui::GetFontSize() + ImGui::GetStyle().ItemInnerSpacing.x; }

// An eye (open: shown; shut with a slash: hidden) or a padlock (shut: locked), as a button
// drawn with lines, since the font has no icons. True when clicked.
bool iconButton(const char* id, bool padlock, bool on, const char* tip) {
  const float size = ImGui::GetFontSize();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::InvisibleButton(id, ImVec2(iconWidth(), ImGui::GetTextLineHeight()));
  const bool hovered = ImGui::IsItemHovered();
  if (hovered) ImGui::SetTooltip("%s", tip);
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImU32 strong = ImGui::GetColorU32(hovered ? ImGuiCol_Text : ImGuiCol_Text, hovered ? 1.0f : 0.85f);
  const ImU32 faint = ImGui::GetColorU32(ImGuiCol_TextDisabled, hovered ? 1.0f : 0.55f);
  const ImVec2 c(at.x + size * 0.5f, at.y + ImGui::GetTextLineHeight() * 0.5f);
  if (padlock) {
    const ImU32 col = on ? IM_COL32(255, 200, 70, 255) : faint;
    const float w = size * 0.62f, h = size * 0.42f;
    const ImVec2 body(c.x - w * 0.5f, c.y - h * 0.15f);
    if (on) d->AddRectFilled(body, ImVec2(body.x + w, body.y + h), col, 1.5f);
    else d->AddRect(body, ImVec2(body.x + w, body.y + h), col, 1.5f);
    // The shackle: shut over the body, or lifted and open on one side.
    const float r = w * 0.32f, lift = on ? 0.0f : size * 0.12f;
    d->PathArcTo(ImVec2(c.x, body.y - lift), r, 3.14159f, on ? 2.0f * 3.14159f : 1.75f * 3.14159f, 10);
    d->PathStroke(col, 0, 1.6f);
    d->AddLine(ImVec2(c.x - r, body.y - lift), ImVec2(c.x - r, body.y), col, 1.6f);
    if (on) d->AddLine(ImVec2(c.x + r, body.y), ImVec2(c.x + r, body.y), col, 1.6f);
  } else {
    const ImU32 col = on ? strong : faint;
    const float w = size * 0.45f, h = size * 0.28f;
    // Two arcs for the lids, a dot for the pupil; hidden: a slash across.
    d->PathArcTo(ImVec2(c.x, c.y + h), std::sqrt(w * w + h * h), -3.14159f * 0.5f - std::atan2(w, h), -3.14159f * 0.5f + std::atan2(w, h), 10);
    d->PathStroke(col, 0, 1.4f);
    d->PathArcTo(ImVec2(c.x, c.y - h), std::sqrt(w * w + h * h), 3.14159f * 0.5f - std::atan2(w, h), 3.14159f * 0.5f + std::atan2(w, h), 10);
    d->PathStroke(col, 0, 1.4f);
    if (on) d->AddCircleFilled(c, size * 0.13f, col);
    else d->AddLine(ImVec2(c.x - w, c.y + h), ImVec2(c.x + w, c.y - h), col, 1.4f);
  }
  return clicked;
}

// `text` shortened in the middle ("mixamorig:Left…Index3") to fit `width` pixels.
std::string elideMiddle(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  const char* dots = "...";
  size_t keep = text.size();
  while (keep > 2) {
    --keep;
    const size_t head = (keep + 1) / 2, tail = keep - head;
    std::string s = text.substr(0, head) + dots + text.substr(text.size() - tail);
    if (ImGui::CalcTextSize(s.c_str()).x <= width) return s;
  }
  return text.substr(0, 1) + dots;
}

// The width the tree needs to show every row whole at `depth` (the widest row under `node`).
float widestRow(const Model& m, int node, int depth) {
  if (depth > 256) return 0;
  const ImGuiStyle& st = ImGui::GetStyle();
  float w = static_cast<float>(depth) * st.IndentSpacing + ImGui::GetTreeNodeToLabelSpacing() +
            ImGui::CalcTextSize(rowLabel(m, node).c_str()).x;
  if (const std::string* bone = m.avatar.boneOf(node)) w += ImGui::GetFontSize() * 0.7f + ImGui::CalcTextSize(bone->c_str()).x;
  w += 2.0f * iconWidth() + st.ItemSpacing.x;
  for (int c : m.nodes[node].children) w = std::max(w, widestRow(m, c, depth + 1));
  return w;
}

void nodeRow(TreeContext& t, int node, int depth) {
  const Model& m = t.s.doc.model;
  if (depth > 256) return;  // deeper than any rig; the tree stays usable
  const Node& n = m.nodes[node];
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                             ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_AllowItemOverlap;
  if (n.children.empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
  const bool selected = node == t.s.selected;
  if (selected) flags |= ImGuiTreeNodeFlags_Selected;
  if (depth < 2) flags |= ImGuiTreeNodeFlags_DefaultOpen;
  if (t.openPath.count(node)) ImGui::SetNextItemOpen(true);
  if (t.ui.treeOpenAll != 0 && !n.children.empty()) ImGui::SetNextItemOpen(t.ui.treeOpenAll > 0);
  const bool isJoint = t.joints.count(node) > 0;
  // The label takes what the icons leave; a name too long loses its middle.
  const float rowStart = ImGui::GetCursorPosX();
  const float iconsAt = ImGui::GetWindowContentRegionMax().x - 2.0f * iconWidth();
  const std::string full = rowLabel(m, node);
  const std::string label = elideMiddle(full, iconsAt - rowStart - ImGui::GetTreeNodeToLabelSpacing() - ImGui::GetStyle().ItemSpacing.x);
  t.ui.treeRows.emplace_back(node, label);
  // Selected: white on a strong blue, whatever the kind of node.
  int colours = 0;
  if (selected) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 255, 255, 255));
    ImGui::PushStyleColor(ImGuiCol_Header, IM_COL32(38, 110, 220, 255));
    ImGui::PushStyleColor(ImGuiCol_HeaderHovered, IM_COL32(58, 130, 240, 255));
    colours = 3;
  } else if (!isJoint) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    colours = 1;
  }
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<intptr_t>(node)), flags, "%s", label.c_str());
  ImGui::PopStyleColor(colours);
  const bool rowHovered = ImGui::IsItemHovered();
  const bool rowClicked = ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen();
  ImGui::PushID(node);
  if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) ImGui::OpenPopup("row");  // the row's, not an icon's
  ImGui::PopID();
  if (label == full)
    secondaryText(m.avatar.boneOf(node), label, ImGui::GetTreeNodeToLabelSpacing(),
                  ImGui::GetWindowPos().x + iconsAt - ImGui::GetStyle().ItemSpacing.x);
  else if (rowHovered) ImGui::SetTooltip("%s", full.c_str());
  if (rowClicked) select(t.s, node);
  if (isJoint) {
    ImGui::PushID(node);
    ImGui::SameLine(iconsAt);
    const bool shown = !t.s.hiddenJoints.count(node);
    if (iconButton("eye", false, shown, shown ? "Shown in the viewport: click to hide" : "Hidden in the viewport: click to show")) {
      if (shown) t.s.hiddenJoints.insert(node);
      else t.s.hiddenJoints.erase(node);
    }
    rememberWidget(t.ui, "tree:eye:" + nodeName(m, node));
    ImGui::SameLine(0, 0);
    const int slot = t.skin >= 0 ? skinSlotOf(m.skins[t.skin], node) : -1;
    if (slot >= 0) {
      auto& locked = t.s.paint.rules.locked;
      const bool on = locked.count(static_cast<uint16_t>(slot)) > 0;
      if (iconButton("lock", true, on, on ? "Weights locked: painting leaves them. Click to unlock" : "Click to lock its weights while painting")) {
        if (on) locked.erase(static_cast<uint16_t>(slot));
        else locked.insert(static_cast<uint16_t>(slot));
      }
      rememberWidget(t.ui, "tree:lock:" + nodeName(m, node));
    }
    ImGui::PopID();
  }
  ImGui::PushID(node);
  if (ImGui::BeginPopup("row")) {  // right click: what a rigger does next with a joint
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
  ImGui::PopID();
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
    TreeContext t{s, ui, {s.joints.begin(), s.joints.end()}, {}, activeSkin(s)};
    ui.treeRows.clear();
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
    int openAll = 0;
    if (ImGui::SmallButton("Expand all")) openAll = 1;
    rememberWidget(ui, "tree:expand-all");
    ImGui::SameLine();
    if (ImGui::SmallButton("Collapse all")) openAll = -1;
    rememberWidget(ui, "tree:collapse-all");
    ImGui::SameLine();
    // Wide enough for the deepest row whole, within what the layout allows a side panel.
    auto fitted = [&] {
      float w = 0;
      for (size_t n = 0; n < m.nodes.size(); ++n)
        if (m.nodes[n].parent < 0) w = std::max(w, widestRow(m, static_cast<int>(n), 0));
      return w + 2.0f * ImGui::GetStyle().WindowPadding.x + ImGui::GetStyle().ScrollbarSize;
    };
    if (ImGui::SmallButton("Fit")) ui.leftWidth = std::min(fitted(), ImGui::GetIO().DisplaySize.x * 0.4f) / ui.uiScale;
    // A model opened while the panel has its default width (the user never set one): it widens
    // (never narrows) to fit the model's names, up to 30% of the window, so a 70-joint rig's
    // names read whole by default. A width the user dragged stays as it is.
    const std::string model = s.path + "|" + s.displayName;
    if (ui.treeFittedFor != model) {
      ui.treeFittedFor = model;
      if (ui.leftWidth == UiState{}.leftWidth)
        ui.leftWidth = std::max(ui.leftWidth, std::min(fitted(), ImGui::GetIO().DisplaySize.x * 0.3f) / ui.uiScale);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Widen the panel to show the longest names whole");
    rememberWidget(ui, "tree:fit");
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
    ui.treeOpenAll = openAll;  // applied as the rows are drawn next frame
    ImGui::EndChild();
  }
  ImGui::End();
}

}  // namespace skin::app::ui
