#include "app/vertex_selection.h"

#include <algorithm>
#include <map>

namespace skin::app {
namespace {

using Key = PrimitiveKey;

// Puts `picked` (flags) into the stored selection of `key` as the mode says.
void apply(ViewerState& s, const Key& key, const std::vector<char>& picked, SelectMode mode) {
  std::vector<char>& sel = s.vertexSelection[key];
  if (sel.size() != picked.size()) sel.assign(picked.size(), 0);
  for (size_t v = 0; v < picked.size(); ++v) {
    if (mode == SelectMode::Replace) sel[v] = picked[v];
    else if (picked[v]) sel[v] = mode == SelectMode::Add;
  }
  if (std::none_of(sel.begin(), sel.end(), [](char c) { return c != 0; })) s.vertexSelection.erase(key);
}

// The same for flags over a surface's parts (app/paint_groups.h), part by part.
void applyOver(ViewerState& s, const PaintGroup& group, const paint::Parts& parts, const std::vector<char>& picked, SelectMode mode) {
  for (size_t i = 0; i < group.keys.size(); ++i) {
    const auto from = picked.begin() + parts.first(i);
    apply(s, group.keys[i], std::vector<char>(from, from + static_cast<std::ptrdiff_t>(parts.part(i).vertexCount())), mode);
  }
}

// The distinct surfaces the viewer draws skinned (a mesh drawn by several nodes once).
std::vector<size_t> surfacesDrawn(ViewerState& s) {
  const auto& groups = s.painter->groups(s);
  std::vector<size_t> out;
  for (size_t g = 0; g < groups.size(); ++g)
    if (std::none_of(out.begin(), out.end(), [&](size_t o) { return groups[o].keys == groups[g].keys; })) out.push_back(g);
  return out;
}

// The distinct primitives the viewer draws skinned, with a draw of each.
std::vector<std::pair<Key, size_t>> primitivesDrawn(const ViewerState& s) {
  std::vector<std::pair<Key, size_t>> out;
  for (size_t d = 0; d < s.draws.size(); ++d) {
    const Key k = primitiveKey(s.doc.model, s.draws[d]);
    if (std::none_of(out.begin(), out.end(), [&](const auto& e) { return e.first == k; })) out.push_back({k, d});
  }
  return out;
}

}  // namespace

size_t selectedVertexCount(const ViewerState& s) {
  size_t n = 0;
  for (const auto& [key, flags] : s.vertexSelection) n += static_cast<size_t>(std::count(flags.begin(), flags.end(), 1));
  return n;
}

bool hasVertexSelection(const ViewerState& s) { return !s.vertexSelection.empty(); }

std::vector<char> selectionOver(const ViewerState& s, const PaintGroup& group, const paint::Parts& parts) {
  std::vector<char> flags;
  for (size_t i = 0; i < group.keys.size(); ++i) {
    auto it = s.vertexSelection.find(group.keys[i]);
    if (it == s.vertexSelection.end()) continue;
    if (flags.empty()) flags.assign(parts.vertexCount(), 0);
    const size_t n = std::min(it->second.size(), parts.part(i).vertexCount());
    std::copy(it->second.begin(), it->second.begin() + static_cast<std::ptrdiff_t>(n), flags.begin() + parts.first(i));
  }
  return flags;
}

const std::vector<char>* vertexSelectionOf(const ViewerState& s, int mesh, int primitive) {
  auto it = s.vertexSelection.find({mesh, primitive});
  return it == s.vertexSelection.end() ? nullptr : &it->second;
}

void selectInPolygon(ViewerState& s, const ui::ViewportRect& v, const std::vector<glm::vec2>& polygon, SelectMode mode) {
  s.painter->refresh(s);
  const render::Camera& cam = s.camera.camera();
  const glm::mat4 vp = cam.projection(v.size.x / std::max(v.size.y, 1.0f)) * cam.view();
  std::vector<glm::vec2> local;
  for (glm::vec2 p : polygon) local.push_back(p - v.pos);
  for (size_t g : surfacesDrawn(s)) {
    const PaintGroup& group = s.painter->groups(s)[g];
    const auto posed = s.painter->posedOf(g);
    const auto inside = paint::verticesInPolygon(*posed.positions, *posed.normals, vp, v.size, local, !s.paint.selectThrough, cam.eye());
    const paint::Parts parts = partsOf(s.doc.model, group);
    applyOver(s, group, parts, paint::selectionOf(s.painter->topology(s.doc.model, group), parts.vertexCount(), inside), mode);
  }
}

void selectAtHit(ViewerState& s, const RayHit& hit, SelectMode mode) {
  if (!hit.hit || hit.part < 0 || hit.part >= static_cast<int>(s.draws.size())) {
    if (mode == SelectMode::Replace) s.vertexSelection.clear();
    return;
  }
  if (mode == SelectMode::Replace) s.vertexSelection.clear();
  // The vertex and its copies, across the seams of its surface's parts.
  const auto& groups = s.painter->groups(s);
  for (const PaintGroup& group : groups) {
    const int part = partOf(group, static_cast<size_t>(hit.part));
    if (part < 0) continue;
    const paint::Parts parts = partsOf(s.doc.model, group);
    applyOver(s, group, parts, paint::selectionOf(s.painter->topology(s.doc.model, group), parts.vertexCount(), {parts.first(part) + hit.nearestVertex}),
              mode);
    return;
  }
}

void editVertexSelection(ViewerState& s, SelectionOp op) {
  for (size_t g : surfacesDrawn(s)) {
    const PaintGroup& group = s.painter->groups(s)[g];
    const paint::Parts parts = partsOf(s.doc.model, group);
    std::vector<char> flags = op == SelectionOp::None ? std::vector<char>{} : selectionOver(s, group, parts);
    if (flags.empty()) flags.assign(parts.vertexCount(), 0);
    const auto& topo = s.painter->topology(s.doc.model, group);
    switch (op) {
      case SelectionOp::All: std::fill(flags.begin(), flags.end(), 1); break;
      case SelectionOp::Invert:
        for (char& f : flags) f = !f;
        break;
      case SelectionOp::Grow: paint::growSelection(topo, flags); break;  // across the seams between parts
      case SelectionOp::Shrink: paint::shrinkSelection(topo, flags); break;
      case SelectionOp::None: break;
    }
    applyOver(s, group, parts, flags, SelectMode::Replace);
  }
}

bool selectByInfluence(ViewerState& s, float threshold) {
  bool any = false;
  s.vertexSelection.clear();
  for (const auto& [key, d] : primitivesDrawn(s)) {
    const int slot = s.selected >= 0 ? skinSlotOf(s.doc.model.skins[s.draws[d].skin], s.selected) : -1;
    if (slot < 0) continue;
    any = true;
    apply(s, key, paint::selectByInfluence(s.doc.model.meshes[key.first].primitives[key.second], static_cast<uint16_t>(slot), threshold),
          SelectMode::Replace);
  }
  return any;
}

std::vector<SelectionInfluence> selectionInfluences(ViewerState& s) {
  struct Sum {
    double weighted = 0;
    size_t vertices = 0;
    float min = 1e30f, max = -1e30f;
  };
  std::map<std::string, Sum> sums;
  size_t total = 0;
  for (const auto& [key, d] : primitivesDrawn(s)) {
    const auto* flags = vertexSelectionOf(s, key.first, key.second);
    if (!flags) continue;
    const Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    const size_t n = static_cast<size_t>(std::count(flags->begin(), flags->end(), 1));
    total += n;
    const auto& joints = s.doc.model.skins[s.draws[d].skin].joints;
    for (const auto& in : paint::summarizeInfluences(prim, *flags)) {
      Sum& sum = sums[in.joint < joints.size() ? nodeName(s.doc.model, joints[in.joint]) : "?"];
      sum.weighted += static_cast<double>(in.average) * static_cast<double>(n);
      sum.vertices += n;
      sum.min = std::min(sum.min, in.min);
      sum.max = std::max(sum.max, in.max);
    }
  }
  std::vector<SelectionInfluence> out;
  for (const auto& [name, sum] : sums)
    // A primitive where the joint is absent counts as 0 there.
    out.push_back({name, static_cast<float>(sum.weighted / static_cast<double>(std::max<size_t>(total, 1))),
                   sum.vertices < total ? 0.0f : sum.min, sum.max});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.average > b.average; });
  return out;
}

}  // namespace skin::app
