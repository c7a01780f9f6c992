// Paint mode's vertex selection over the viewports: each selected vertex as a dot where the
// mesh is posed, and the box or lasso of a selection drag in progress.
#include <imgui.h>

#include <algorithm>

#include "app/joint_drag.h"
#include "app/panels/panels.h"

namespace skin::app::ui {

void selectionOverlay(ViewerState& s, const std::vector<ViewportRect>& viewports) {
  if (!s.paintMode) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float scale = ImGui::GetFontSize() / 13.0f;
  if (!s.vertexSelection.empty()) {
    s.painter->refresh(s);
    const render::Camera& cam = s.camera.camera();
    // A million dots would cost the frame more than the mesh: past this many, every n-th.
    constexpr size_t kMostDots = 50000;
    size_t selected = 0;
    for (const auto& [key, flags] : s.vertexSelection) selected += static_cast<size_t>(std::count(flags.begin(), flags.end(), 1));
    const size_t stride = std::max<size_t>(1, (selected + kMostDots - 1) / kMostDots);
    for (const auto& v : viewports) {
      dl->PushClipRect(ImVec2(v.pos.x, v.pos.y), ImVec2(v.pos.x + v.size.x, v.pos.y + v.size.y), true);
      const glm::mat4 vp = cam.projection(v.size.x / std::max(v.size.y, 1.0f)) * cam.view();
      size_t k = 0;
      for (size_t d = 0; d < s.draws.size() && d < s.painter->posed().size(); ++d) {
        const SkinnedDraw& draw = s.draws[d];
        auto it = s.vertexSelection.find({s.doc.model.nodes[draw.node].mesh, draw.primitive});
        if (it == s.vertexSelection.end()) continue;
        const auto& posed = s.painter->posed()[d].positions;
        for (size_t i = 0; i < it->second.size() && i < posed.size(); ++i) {
          if (!it->second[i] || k++ % stride) continue;
          const glm::vec4 clip = vp * glm::vec4(posed[i], 1.0f);
          if (clip.w <= 0) continue;
          const glm::vec2 px = v.pos + glm::vec2((clip.x / clip.w * 0.5f + 0.5f) * v.size.x, (0.5f - 0.5f * clip.y / clip.w) * v.size.y);
          dl->AddRectFilled(ImVec2(px.x - 1.5f * scale, px.y - 1.5f * scale), ImVec2(px.x + 1.5f * scale, px.y + 1.5f * scale),
                            IM_COL32(255, 150, 40, 230));
        }
      }
      dl->PopClipRect();
    }
  }
  const Gesture& g = s.gesture;
  if (g.kind != Gesture::Kind::Select || !g.moved) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const ImU32 line = IM_COL32(255, 255, 255, 220), fill = IM_COL32(255, 255, 255, 30);
  if (g.lasso.size() >= 2) {
    std::vector<ImVec2> path;
    for (glm::vec2 p : g.lasso) path.emplace_back(p.x, p.y);
    dl->AddPolyline(path.data(), static_cast<int>(path.size()), line, ImDrawFlags_Closed, 1.5f * scale);
  } else {
    const ImVec2 a(std::min(g.pressAt.x, m.x), std::min(g.pressAt.y, m.y)), b(std::max(g.pressAt.x, m.x), std::max(g.pressAt.y, m.y));
    dl->AddRectFilled(a, b, fill);
    dl->AddRect(a, b, line, 0.0f, 0, 1.5f * scale);
  }
}

}  // namespace skin::app::ui
