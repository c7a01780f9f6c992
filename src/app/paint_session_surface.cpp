// PaintSession's surface: the posed meshes the brush works on, the triangle trees over them,
// the surfaces (app/paint_groups.h) with their welded topology, their mirror maps and the points
// on no triangle, made on the UI thread when first wanted or landed from a PaintSurfaceJob.
#include <algorithm>

#include "app/paint_session.h"
#include "app/viewer_state.h"
#include "core/mesh/bounds.h"
#include "core/skinning/redeform.h"

namespace skin::app {

void PaintSession::syncGroups(const ViewerState& s) {
  std::vector<std::pair<int, int>> drawn;
  for (const auto& d : s.draws) drawn.emplace_back(d.node, d.primitive);
  if (drawn == groupsFor_ && !groups_.empty()) return;
  groups_ = paintGroups(s.doc.model, s.draws);
  groupsFor_ = std::move(drawn);
  joined_.assign(groups_.size(), Joined{});
}

const std::vector<PaintGroup>& PaintSession::groups(const ViewerState& s) {
  syncGroups(s);
  return groups_;
}

void PaintSession::refresh(const ViewerState& s) {
  syncGroups(s);
  const Method method = s.view.methods[0];  // the brush works on the surface the first viewport shows
  if (posedSeen_ != 0 && !s.doc.changes.since(Change::Pose, posedSeen_) &&
      !s.doc.changes.since(Change::Weights, posedSeen_) && posedMethod_ == method &&
      posed_.size() == s.draws.size())
    return;
  posed_ = deformDraws(s.doc.model, s.draws, s.doc.pose, {method, Kernel::Fast, 0});
  for (auto& j : joined_) j.valid = false;
  if (triangles_.size() != s.draws.size()) {
    triangles_.clear();
    trees_.clear();
    loose_.clear();
    for (const auto& d : s.draws)
      triangles_.push_back(s.doc.model.meshes[s.doc.model.nodes[d.node].mesh].primitives[d.primitive].triangles());
  }
  treesFitted_ = false;  // refitted when next picked or painted, not on every pose change
  posedSeen_ = s.doc.changes.latest();
  posedMethod_ = method;
}

PaintSession::PosedSurface PaintSession::posedOf(size_t group) {
  const PaintGroup& g = groups_[group];
  if (g.draws.size() == 1) return {&posed_[g.draws[0]].positions, &posed_[g.draws[0]].normals};
  Joined& j = joined_[group];
  if (!j.valid) {
    j.positions.clear();
    j.normals.clear();
    bool normalsEach = true;
    for (size_t d : g.draws) {
      j.positions.insert(j.positions.end(), posed_[d].positions.begin(), posed_[d].positions.end());
      normalsEach = normalsEach && posed_[d].normals.size() == posed_[d].positions.size();
    }
    if (normalsEach)
      for (size_t d : g.draws) j.normals.insert(j.normals.end(), posed_[d].normals.begin(), posed_[d].normals.end());
    j.valid = true;
  }
  return {&j.positions, &j.normals};
}

void PaintSession::fitTrees(const ViewerState& s) {
  refresh(s);
  if (treesFitted_) return;
  if (trees_.size() != posed_.size()) {
    trees_.clear();
    for (size_t d = 0; d < posed_.size(); ++d)
      trees_.push_back(TriangleBvh::fromIndexList(posed_[d].positions, triangles_[d]));
  } else {
    for (size_t d = 0; d < posed_.size(); ++d) trees_[d].refit(posed_[d].positions, 0);
  }
  treesFitted_ = true;
}

void PaintSession::prepare(ViewerState& s) {
  if (surfaceJob_) {
    if (!surfaceJob_->done()) return;
    land(s);
    s.hoverViewport = -1;  // the pointer's hit, unknown while preparing, is picked again
    return;
  }
  const bool made = triangles_.size() == s.draws.size() && trees_.size() == s.draws.size();
  if (made || s.paint.referencePaths || surfaceTriangles(s.doc.model, s.draws) < s.paint.backgroundFrom) return;
  surfaceJob_ = std::make_shared<PaintSurfaceJob>(sharedModel(s), s.draws, s.doc.pose, s.view.methods[0], s.doc.changes.latest());
}

void PaintSession::awaitSurface(const ViewerState& s) {
  if (!surfaceJob_) return;
  surfaceJob_->wait();
  land(s);
}

bool PaintSession::land(const ViewerState& s) {
  Releasing job(s.offThread, std::move(surfaceJob_));
  // Another mesh since (a binding, an undo of one): made from geometry that is gone.
  if (s.doc.changes.since(Change::Model, job->serial())) return false;
  PaintSurface surface = job->take();
  if (surface.trees.size() != s.draws.size()) return false;  // cancelled
  syncGroups(s);
  triangles_ = std::move(surface.triangles);
  trees_ = std::move(surface.trees);
  for (auto& [key, topo] : surface.topology) topology_.try_emplace(key, std::move(topo));
  for (auto& [key, points] : surface.loose) loose_.try_emplace(key, std::move(points));
  for (auto& j : joined_) j.valid = false;
  if (!s.doc.changes.since(Change::Pose, job->serial()) && !s.doc.changes.since(Change::Weights, job->serial()) &&
      job->method() == s.view.methods[0]) {
    posed_ = std::move(surface.posed);
    posedMethod_ = job->method();
    posedSeen_ = job->serial();
    treesFitted_ = true;
  } else {
    posedSeen_ = 0;  // posed again at the next pick, and the trees refitted to it
    treesFitted_ = false;
  }
  return true;
}

paint::PointLocator PaintSession::locator(const ViewerState& s, size_t group) {
  const PaintGroup& g = groups_[group];
  const paint::Parts parts = partsOf(s.doc.model, g);
  auto it = loose_.find(g.keys);
  if (it == loose_.end())
    it = loose_.emplace(g.keys, paint::loosePoints(topology(s.doc.model, g), joinTriangles(g, triangles_, parts))).first;
  paint::PointLocator out{{}, &it->second, &marks_};
  for (size_t i = 0; i < g.draws.size(); ++i) out.trees.push_back({&trees_[g.draws[i]], parts.first(i)});
  return out;
}

bool PaintSession::followDab(const ViewerState& s, const std::map<PrimitiveKey, std::vector<uint32_t>>& vertices) {
  const DeformOptions options{*posedMethod_, Kernel::Fast, 1};
  for (size_t d = 0; d < s.draws.size() && d < posed_.size(); ++d) {
    auto it = vertices.find(primitiveKey(s.doc.model, s.draws[d]));
    if (it == vertices.end()) continue;
    if (!redeformVertices(s.doc.model, s.draws, d, s.doc.pose, options, it->second, posed_[d])) return false;
    if (treesFitted_ && d < trees_.size()) trees_[d].refitVertices(posed_[d].positions, it->second);
  }
  // The joined surfaces follow at the same vertices.
  for (size_t g = 0; g < groups_.size() && g < joined_.size(); ++g) {
    Joined& j = joined_[g];
    if (!j.valid) continue;
    const paint::Parts parts = partsOf(s.doc.model, groups_[g]);
    for (size_t i = 0; i < groups_[g].draws.size(); ++i) {
      auto it = vertices.find(groups_[g].keys[i]);
      if (it == vertices.end()) continue;
      const DeformedPrimitive& posed = posed_[groups_[g].draws[i]];
      for (uint32_t v : it->second) {
        j.positions[parts.first(i) + v] = posed.positions[v];
        if (!j.normals.empty()) j.normals[parts.first(i) + v] = posed.normals[v];
      }
    }
  }
  posedSeen_ = s.doc.changes.latest();  // up to date with this dab's weights
  return true;
}

const paint::Topology& PaintSession::topology(const Model& model, const PaintGroup& group) {
  auto it = topology_.find(group.keys);
  // Seams weld within a millionth of the surface's size (the tolerance every tool shares),
  // across its parts.
  if (it == topology_.end()) it = topology_.emplace(group.keys, paint::weldParts(partsOf(model, group))).first;
  return it->second;
}

const std::vector<uint32_t>& PaintSession::mirrorOf(const Model& model, const PaintGroup& group, int axis) {
  if (axis != mirrorAxis_) {
    mirror_.clear();
    mirrorAxis_ = axis;
  }
  auto it = mirror_.find(group.keys);
  if (it == mirror_.end()) {
    const auto& t = topology(model, group);
    const paint::Parts parts = partsOf(model, group);
    // Tolerance from the surface's own (mesh-space) size.
    Bounds b;
    for (size_t i = 0; i < parts.count(); ++i) {
      const Bounds part = boundsOf(parts.part(i).positions);
      if (part.empty()) continue;
      b.add(part.min);
      b.add(part.max);
    }
    const float tolerance = std::max(1e-3f * b.diagonal(), 1e-9f);
    it = mirror_.emplace(group.keys, paint::mirrorPoints(parts, t, axis, tolerance)).first;
  }
  return it->second;
}

}  // namespace skin::app
