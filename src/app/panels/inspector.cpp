// The inspector on the right: the selected joint's exact values, the drag tool, animation,
// the LBS/DQS comparison, view settings and what the loader said about the model.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/panels/panels.h"
#include "core/math/euler.h"

namespace skin::app::ui {
namespace {

// One undo step per widget gesture: the drag (or typed value) from activation to release.
// Deactivation first: tabbing from one field of a group to the next reports both in one frame.
void trackGesture(ViewerState& s, const std::string& label) {
  if (ImGui::IsItemDeactivated()) endPoseGesture(s, label);
  if (ImGui::IsItemActivated()) beginPoseGesture(s);
}

void setLive(ViewerState& s, int node, const Trs& trs) {
  setLocal(s.doc.pose, node, trs);
  poseChanged(s);
}

}  // namespace

void jointSection(ViewerState& s, UiState& ui) {
  if (s.selected < 0) {
    ImGui::TextWrapped("Select a joint in the tree, or click one in the viewport.");
    return;
  }
  const Model& m = s.doc.model;
  const int n = s.selected;
  const std::string name = nodeName(m, n);
  ImGui::Text("%s", name.c_str());
  if (m.nodes[n].parent >= 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("child of %s", nodeName(m, m.nodes[n].parent).c_str());
  }
  ImGui::PushID(n);  // widget state belongs to this joint, not to whichever is selected next
  Trs trs = s.doc.pose.local[n];
  const float step = std::max(s.modelSize * 0.001f, 1e-5f);
  if (ImGui::DragFloat3("Translation", &trs.translation.x, step, 0, 0, "%.4f")) setLive(s, n, trs);
  trackGesture(s, "Move " + name);

  if (ui.eulerNode != n || !(ui.eulerFor == trs.rotation)) {
    ui.eulerNode = n;
    ui.eulerFor = trs.rotation;
    ui.euler = eulerXyzDegrees(trs.rotation);
  }
  if (ImGui::DragFloat3("Rotation XYZ", &ui.euler.x, 0.5f, 0, 0, "%.2f\xc2\xb0")) {
    trs.rotation = quatFromEulerXyzDegrees(ui.euler);
    setLive(s, n, trs);
    ui.eulerFor = s.doc.pose.local[n].rotation;
  }
  trackGesture(s, "Rotate " + name);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Euler angles in degrees, Blender's XYZ order (x first)");

  glm::vec4 q(trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w);
  if (ImGui::DragFloat4("Quaternion", &q.x, 0.002f, -1.0f, 1.0f, "%.4f")) {
    trs.rotation = safeNormalize(glm::quat(q.w, q.x, q.y, q.z));
    setLive(s, n, trs);
  }
  trackGesture(s, "Rotate " + name);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("x, y, z, w (glTF order); kept unit length");

  if (ImGui::DragFloat3("Scale", &trs.scale.x, 0.005f, 0, 0, "%.4f")) setLive(s, n, trs);
  trackGesture(s, "Scale " + name);

  if (ImGui::Button("Reset joint")) resetJoint(s);
  ImGui::SameLine();
  if (ImGui::Button("Rest pose")) resetToRest(s);
  ImGui::SameLine();
  ImGui::BeginDisabled(m.skins.empty());
  if (ImGui::Button("Bind pose")) resetToBind(s);
  ImGui::EndDisabled();
  ImGui::PopID();
}

void toolSection(ViewerState& s) {
  int tool = static_cast<int>(s.tool);
  ImGui::RadioButton("Rotate (R)", &tool, 0);
  ImGui::SameLine();
  ImGui::RadioButton("IK drag (I)", &tool, 1);
  s.tool = static_cast<DragTool>(tool);
  if (s.tool == DragTool::Rotate) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("Drag the ring around the selected joint to turn it about the view axis, inside the ring "
                       "for a trackball. Hold X, Y or Z while dragging to turn about the joint's own axis.");
    ImGui::PopStyleColor();
  } else {
    ImGui::SliderInt("Chain length", &s.ikChain, 1, 12);
    if (s.selected >= 0) {
      std::string chain = nodeName(s.doc.model, s.selected);
      int p = s.doc.model.nodes[s.selected].parent;
      for (int k = 0; k < s.ikChain && p >= 0; ++k, p = s.doc.model.nodes[p].parent)
        chain += " < " + nodeName(s.doc.model, p);
      ImGui::TextWrapped("Moves: %s", chain.c_str());
    }
  }
}

void animationSection(ViewerState& s, UiState& ui) {
  const auto& anims = s.doc.model.animations;
  const int n = static_cast<int>(anims.size());
  auto nameOf = [&](int i) -> std::string {
    if (i < 0) return "None (pose only)";
    if (i == n) return s.recorded.name;
    return anims[i].name.empty() ? "animation " + std::to_string(i) : anims[i].name;
  };
  if (ImGui::BeginCombo("Clip", nameOf(s.animation).c_str())) {
    if (ImGui::Selectable(nameOf(-1).c_str(), s.animation < 0)) setAnimation(s, -1);
    for (int i = 0; i < n; ++i) {
      ImGui::PushID(i);
      char label[64];
      std::snprintf(label, sizeof label, " (%.2f s)", anims[i].duration());
      if (ImGui::Selectable((nameOf(i) + label).c_str(), s.animation == i)) setAnimation(s, i);
      ImGui::PopID();
    }
    if (!s.recorded.channels.empty() && ImGui::Selectable(nameOf(n).c_str(), s.animation == n)) setAnimation(s, n);
    ImGui::EndCombo();
  }
  const Animation* a = currentAnimation(s);
  ImGui::BeginDisabled(a == nullptr);
  if (ImGui::Button("|<")) setTime(s, s.player.start());
  ImGui::SameLine();
  if (ImGui::Button(s.player.playing() ? "Pause" : "Play", ImVec2(60 * (ImGui::GetFontSize() / 13.0f), 0)))
    s.player.toggle();
  rememberWidget(ui, "play");
  ImGui::SameLine();
  if (ImGui::Button(">|")) setTime(s, s.player.end());
  ImGui::SameLine();
  bool loop = s.player.loop();
  if (ImGui::Checkbox("Loop", &loop)) s.player.setLoop(loop);
  float speed = s.player.speed();
  if (ImGui::SliderFloat("Speed", &speed, -2.0f, 2.0f, "%.2fx")) s.player.setSpeed(speed);
  float t = s.player.time();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##timeline", &t, s.player.start(), std::max(s.player.end(), s.player.start() + 1e-3f),
                         "%.3f s"))
    setTime(s, t);
  s.scrubbing = ImGui::IsItemActive();
  rememberWidget(ui, "timeline");
  ImGui::EndDisabled();
  ImGui::Separator();
  const size_t keys = s.recorded.samplers.empty() ? 0 : s.recorded.samplers[0].times.size();
  if (!a || s.animation == n) {
    // No clip to take the time from: keys go where this says.
    ImGui::SetNextItemWidth(100 * (ImGui::GetFontSize() / 13.0f));
    ImGui::DragFloat("Key time", &s.keyTime, 0.02f, 0.0f, 3600.0f, "%.2f s");
  }
  if (ImGui::Button("Set key (K)")) setKeyNow(s);
  ImGui::SameLine();
  ImGui::Text("%zu key%s recorded", keys, keys == 1 ? "" : "s");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Records every joint at the current time into \"Recorded keys\"; File > Export Keys saves them.");
  ImGui::BeginDisabled(keys == 0);
  if (ImGui::Button("Clear keys")) {
    if (s.animation == n) setAnimation(s, -1);
    s.recorded.channels.clear();
    s.recorded.samplers.clear();
    s.recorded.start = s.recorded.end = 0;
  }
  ImGui::EndDisabled();
}

void compareSection(ViewerState& s, UiState& ui) {
  const char* methods[] = {"LBS", "DQS"};
  int left = static_cast<int>(s.view.left), right = static_cast<int>(s.view.right);
  ImGui::SetNextItemWidth(80 * (ImGui::GetFontSize() / 13.0f));
  if (ImGui::Combo(s.view.split ? "Left" : "Method", &left, methods, 2)) s.view.left = static_cast<Method>(left);
  if (s.view.split) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80 * (ImGui::GetFontSize() / 13.0f));
    if (ImGui::Combo("Right", &right, methods, 2)) s.view.right = static_cast<Method>(right);
  }
  ImGui::Checkbox("Split view (S)", &s.view.split);
  rememberWidget(ui, "split");
  ImGui::SameLine();
  ImGui::Checkbox("Difference (D)", &s.view.difference);
  rememberWidget(ui, "difference");
  if (s.view.difference) {
    ImGui::Checkbox("Automatic scale", &s.view.autoDifferenceScale);
    if (!s.view.autoDifferenceScale)
      ImGui::DragFloat("Red at", &s.view.differenceScale, s.modelSize * 1e-4f, 1e-6f, s.modelSize, "%.5f units");
  }
  ImGui::Separator();
  const MethodComparison& c = s.comparison;
  if (s.draws.empty()) {
    ImGui::TextWrapped("This model has no skinned mesh: both methods draw the same.");
    return;
  }
  ImGui::Text("Largest LBS-DQS distance");
  ImGui::Text("  %.5g units (%.3g%% of the model)", c.largest, 100.0 * c.largest / std::max(c.modelSize, 1e-12f));
  if (c.closed && c.restVolume != 0) {
    ImGui::Text("Volume relative to rest");
    ImGui::Text("  LBS %.2f%%   DQS %.2f%%", 100.0 * c.lbsVolume / c.restVolume, 100.0 * c.dqsVolume / c.restVolume);
  } else {
    ImGui::TextWrapped("Volume: not defined, the skinned mesh is open (not a closed manifold surface).");
  }
}

void viewSection(ViewerState& s) {
  ImGui::SliderFloat("Exposure", &s.view.exposure, 0.1f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  const char* tonemaps[] = {"None (clamp)", "Reinhard", "ACES"};
  int tm = static_cast<int>(s.view.tonemap);
  if (ImGui::Combo("Tone mapping", &tm, tonemaps, 3)) s.view.tonemap = static_cast<render::Tonemap>(tm);
  ImGui::Checkbox("Skeleton", &s.view.skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("Grid", &s.view.grid);
  ImGui::SameLine();
  ImGui::Checkbox("Anti-aliasing", &s.view.antialias);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("4x multisampling; off draws faster on software GL (llvmpipe)");
  if (ImGui::Button("Frame (F)")) s.frameRequested = true;
}

void inspectorPanel(ViewerState& s, UiState& ui, glm::vec2 pos, glm::vec2 size) {
  ImGui::SetNextWindowPos(ImVec2(pos.x, pos.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(size.x, size.y), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(160, size.y), ImVec2(ImGui::GetIO().DisplaySize.x * 0.4f, size.y));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Inspector", nullptr, flags)) {
    // Dragging the left edge resizes it; the layout keeps its right edge on the window's.
    ui.rightWidth = ImGui::GetWindowWidth() / ui.uiScale;
    if (ImGui::CollapsingHeader("Joint", ImGuiTreeNodeFlags_DefaultOpen)) jointSection(s, ui);
    if (ImGui::CollapsingHeader("Weight paint", ImGuiTreeNodeFlags_DefaultOpen)) paintSection(s, ui);
    if (!s.paintMode && ImGui::CollapsingHeader("Drag tool", ImGuiTreeNodeFlags_DefaultOpen)) toolSection(s);
    if (ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) animationSection(s, ui);
    s.comparisonWanted = s.view.difference;
    if (ImGui::CollapsingHeader("Compare LBS | DQS", ImGuiTreeNodeFlags_DefaultOpen)) {
      s.comparisonWanted = true;
      compareSection(s, ui);
    }
    if (ImGui::CollapsingHeader("View")) viewSection(s);
    if (ImGui::CollapsingHeader("Model")) {
      const Model& m = s.doc.model;
      ImGui::TextWrapped("%s", s.path.empty() ? s.displayName.c_str() : s.path.c_str());
      ImGui::Text("%zu vertices, %zu joints, %zu skins", s.vertexCount, s.joints.size(), m.skins.size());
      ImGui::Text("%zu animations, size %.4g units", m.animations.size(), s.modelSize);
      if (!s.loadWarnings.empty() && ImGui::TreeNode("warnings", "%zu warnings", s.loadWarnings.items.size())) {
        for (const auto& w : s.loadWarnings.items) ImGui::TextWrapped("%s", w.c_str());
        ImGui::TreePop();
      }
    }
  }
  ImGui::End();
}

}  // namespace skin::app::ui
