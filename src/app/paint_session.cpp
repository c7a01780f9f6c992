#include "app/paint_session.h"

#include <algorithm>
#include <cmath>

#include "app/joint_drag.h"
#include "app/viewer_state.h"
#include "core/mesh/bounds.h"
#include "core/mesh/topology.h"
#include "core/skinning/redeform.h"
#include "core/util/radix_sort.h"

namespace skin::app {
namespace {

using Key = std::pair<int, int>;

Key keyOf(const Model& m, const SkinnedDraw& d) { return {m.nodes[d.node].mesh, d.primitive}; }

}  // namespace

void PaintSession::refresh(const ViewerState& s) {
  const Method method = s.view.methods[0];  // the brush works on the surface the first viewport shows
  if (posedSeen_ != 0 && !s.doc.changes.since(Change::Pose, posedSeen_) &&
      !s.doc.changes.since(Change::Weights, posedSeen_) && posedMethod_ == method &&
      posed_.size() == s.draws.size())
    return;
  posed_ = deformDraws(s.doc.model, s.draws, s.doc.pose, {method, Kernel::Fast, 0});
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
  triangles_ = std::move(surface.triangles);
  trees_ = std::move(surface.trees);
  for (auto& [key, topo] : surface.topology) topology_.try_emplace(key, std::move(topo));
  for (auto& [key, points] : surface.loose) loose_.try_emplace(key, std::move(points));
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

paint::PointLocator PaintSession::locator(const ViewerState& s, size_t draw) {
  const Key key = keyOf(s.doc.model, s.draws[draw]);
  auto it = loose_.find(key);
  if (it == loose_.end())
    it = loose_.emplace(key, paint::loosePoints(topology(s.doc.model, key.first, key.second), triangles_[draw])).first;
  return {&trees_[draw], &it->second, &marks_};
}

bool PaintSession::followDab(const ViewerState& s, const std::map<Key, std::vector<uint32_t>>& vertices) {
  const DeformOptions options{*posedMethod_, Kernel::Fast, 1};
  for (size_t d = 0; d < s.draws.size() && d < posed_.size(); ++d) {
    auto it = vertices.find(keyOf(s.doc.model, s.draws[d]));
    if (it == vertices.end()) continue;
    if (!redeformVertices(s.doc.model, s.draws, d, s.doc.pose, options, it->second, posed_[d])) return false;
    if (treesFitted_ && d < trees_.size()) trees_[d].refitVertices(posed_[d].positions, it->second);
  }
  posedSeen_ = s.doc.changes.latest();  // up to date with this dab's weights
  return true;
}

const paint::Topology& PaintSession::topology(const Model& model, int mesh, int primitive) {
  auto it = topology_.find({mesh, primitive});
  if (it == topology_.end()) {
    // Seams weld within a millionth of the primitive's size (the tolerance every tool shares).
    it = topology_.emplace(Key{mesh, primitive}, weldTopology(model.meshes[mesh].primitives[primitive])).first;
  }
  return it->second;
}

const std::vector<uint32_t>& PaintSession::mirrorOf(const Model& model, int mesh, int primitive, int axis) {
  if (axis != mirrorAxis_) {
    mirror_.clear();
    mirrorAxis_ = axis;
  }
  auto it = mirror_.find({mesh, primitive});
  if (it == mirror_.end()) {
    const auto& t = topology(model, mesh, primitive);
    const Primitive& prim = model.meshes[mesh].primitives[primitive];
    // Tolerance from the primitive's own (mesh-space) size.
    const float tolerance = std::max(1e-3f * boundsOf(prim.positions).diagonal(), 1e-9f);
    it = mirror_.emplace(Key{mesh, primitive}, paint::mirrorPoints(prim, t, axis, tolerance)).first;
  }
  return it->second;
}

void PaintSession::syncMirrorAxis(ViewerState& s) {
  if (axisSet_ >= 0 && s.paint.mirrorAxis != axisSet_) axisChosen_ = true;  // the user's choice stays
  const int skin = activeSkin(s);
  if (axisChosen_ || skin < 0 || skin == axisSkin_) return;
  axisSkin_ = skin;
  axisSet_ = s.paint.mirrorAxis = paint::detectMirrorAxis(s.doc.model, skin);
}

const paint::JointMirroring& PaintSession::jointMirror(const Model& model, int skin, int axis) const {
  // Pairing joints looks at every joint pair: once per skin and axis, not per dab or frame,
  // while the joints keep their names (the pairing reads them).
  std::vector<std::string> names;
  for (int j : model.skins[skin].joints) names.push_back(model.nodes[j].name);
  auto it = jointMirror_.find({skin, axis});
  if (it == jointMirror_.end() || it->second.first != names)
    it = jointMirror_.insert_or_assign(Key{skin, axis}, std::pair{names, paint::mirrorJoints(model, model.skins[skin], axis)}).first;
  return it->second.second;
}

std::string PaintSession::mirrorDescription(const ViewerState& s, paint::JointMirror* mirror) const {
  const int skin = activeSkin(s);
  if (skin < 0 || s.selected < 0) return "";
  const Skin& sk = s.doc.model.skins[skin];
  const int j = skinSlotOf(sk, s.selected);
  if (j < 0) return "";
  const auto& m = jointMirror(s.doc.model, skin, s.paint.mirrorAxis);
  if (mirror) *mirror = m.joints[j];
  return paint::describeMirror(s.doc.model, sk, m, j);
}

int PaintSession::jointSlot(const ViewerState& s, size_t draw) {
  if (s.selected < 0 || draw >= s.draws.size()) return -1;
  return skinSlotOf(s.doc.model.skins[s.draws[draw].skin], s.selected);
}

RayHit PaintSession::pick(const ViewerState& s, const render::Camera& camera, glm::vec2 size, glm::vec2 cursor) {
  if (surfaceJob_) {
    if (!surfaceJob_->done()) return RayHit{};  // not ready: no hit rather than a frozen frame
    land(s);
  }
  refresh(s);
  if (!s.paint.referencePaths) fitTrees(s);
  std::vector<RayPart> parts;
  for (size_t d = 0; d < posed_.size(); ++d)
    parts.push_back({&posed_[d].positions, &triangles_[d], s.paint.referencePaths ? nullptr : &trees_[d]});
  const Ray r = cursorRay(camera, size, cursor);
  return raycast(parts, r.origin, r.direction);
}

float PaintSession::radiusAt(const ViewerState& s, const render::Camera& camera, glm::vec2 size, const RayHit& hit) const {
  if (s.paint.worldRadius) return s.paint.radiusUnits;
  // Model units per pixel at the hit's depth along the view direction.
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye());
  const float depth = std::max(glm::dot(hit.point - camera.eye(), forward), camera.nearPlane);
  const float perPixel = 2.0f * depth * std::tan(glm::radians(camera.fovyDegrees) * 0.5f) / std::max(size.y, 1.0f);
  return s.paint.radiusPixels * perPixel;
}

VertexProbe PaintSession::probe(const ViewerState& s, const RayHit& hit) const {
  VertexProbe p;
  if (!hit.hit || hit.part < 0 || hit.part >= static_cast<int>(s.draws.size())) return p;
  const SkinnedDraw& d = s.draws[hit.part];
  p.mesh = s.doc.model.nodes[d.node].mesh;
  p.primitive = d.primitive;
  p.vertex = hit.nearestVertex;
  if (p.vertex >= s.doc.model.meshes[p.mesh].primitives[p.primitive].vertexCount()) return VertexProbe{};
  const auto& joints = s.doc.model.skins[d.skin].joints;
  for (const auto& in : paint::read(s.doc.model.meshes[p.mesh].primitives[p.primitive], p.vertex))
    p.influences.emplace_back(in.joint < joints.size() ? nodeName(s.doc.model, joints[in.joint]) : "?", in.weight);
  if (p.influences.empty()) p.influences.emplace_back("(skeleton root: no weights)", 1.0f);
  return p;
}

size_t PaintSession::dab(ViewerState& s, const RayHit& hit, float radius, const glm::vec3& eye) {
  awaitSurface(s);
  refresh(s);
  const bool reference = s.paint.referencePaths;
  if (!reference) fitTrees(s);
  if (!hit.hit || s.selected < 0) return 0;
  if (!stroking_) {
    syncMirrorAxis(s);
    stroking_ = true;
    for (auto& [key, changes] : stroke_) changes.clear();  // their index arrays stay for this stroke
    path_.clear();
    strokeJoint_ = nodeName(s.doc.model, s.selected);
  }
  path_.push_back(hit.point);
  pathRadius_ = radius;
  size_t changed = 0;
  std::map<Key, bool> done;  // a primitive drawn by several nodes is painted once
  std::map<Key, std::vector<uint32_t>> moved;  // the vertices whose weights this dab changed
  for (size_t d = 0; d < s.draws.size(); ++d) {
    const int slot = jointSlot(s, d);
    if (slot < 0) continue;
    const Key key = keyOf(s.doc.model, s.draws[d]);
    if (done[key]) continue;
    Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    const auto& topo = topology(s.doc.model, key.first, key.second);
    // On the primitive under the cursor, the connected surface there; on others, the sphere.
    const paint::PointLocator near = reference ? paint::PointLocator{} : locator(s, d);
    paint::Footprint fp = static_cast<int>(d) == hit.part
                              ? paint::connectedFootprint(topo, posed_[d].positions, topo.weld[hit.nearestVertex],
                                                          hit.point, radius, s.paint.brush, reference ? nullptr : &marks_)
                              : paint::footprint(topo, posed_[d].positions, hit.point, radius, s.paint.brush, &near);
    if (fp.points.empty()) continue;
    done[key] = true;
    if (s.paint.frontFacesOnly && !posed_[d].normals.empty()) {
      // Leave out points whose surface faces away: the far side of a thin limb, the back.
      paint::Footprint front;
      for (size_t i = 0; i < fp.points.size(); ++i) {
        const uint32_t v = topo.members[fp.points[i]][0];
        if (glm::dot(posed_[d].normals[v], eye - posed_[d].positions[v]) > 0.0f) {
          front.points.push_back(fp.points[i]);
          front.factor.push_back(fp.factor[i]);
        }
      }
      fp = std::move(front);
    }
    const int slotsBefore = prim.influences;
    auto changes = paint::applyBrush(prim, topo, fp, s.paint.brush, static_cast<uint16_t>(slot), s.paint.rules);
    paint::applyChanges(prim, changes);
    // A sided joint without a partner is never written onto the other side: mirroring skips it.
    const int partner = s.paint.mirror ? jointMirror(s.doc.model, s.draws[d].skin, s.paint.mirrorAxis).joints[slot].partner : -1;
    if (partner >= 0) {
      // The same dab on the other side, for the mirrored joint (a centre joint: itself), at the mirrored points.
      const uint16_t other = static_cast<uint16_t>(partner);
      const auto& mirror = mirrorOf(s.doc.model, key.first, key.second, s.paint.mirrorAxis);
      paint::Footprint mfp;
      for (size_t i = 0; i < fp.points.size(); ++i) {
        const uint32_t m = mirror[fp.points[i]];
        if (m == paint::kNoMirror || (m == fp.points[i] && other == slot)) continue;
        mfp.points.push_back(m);
        mfp.factor.push_back(fp.factor[i]);
      }
      auto mchanges = paint::applyBrush(prim, topo, mfp, s.paint.brush, other, s.paint.rules);
      paint::applyChanges(prim, mchanges);
      paint::mergeChanges(changes, mchanges);
    }
    touch(s.doc, key.first, key.second, changes, slotsBefore);
    changed += changes.size();
    auto& list = moved[key];
    for (const auto& c : changes) list.push_back(c.vertex);
    radixSort(list);
    list.erase(std::unique(list.begin(), list.end()), list.end());
    stroke_[key].merge(std::move(changes));
  }
  if (!changed) return 0;
  if (reference) {
    weightsChanged(s);  // every draw resolved again; the next refresh skins the whole mesh
  } else {
    weightsChanged(s, moved);
    followDab(s, moved);  // false: the method needs the whole mesh, and the next refresh makes it
  }
  return changed;
}

void PaintSession::record(ViewerState& s, const std::string& label, std::map<Key, std::vector<paint::VertexChange>> parts) {
  std::vector<WeightEdit::Part> list;
  for (auto& [key, changes] : parts)
    if (!changes.empty()) list.push_back({key.first, key.second, std::move(changes)});
  if (list.empty()) return;
  s.history.record(std::make_unique<WeightEdit>(label, std::move(list)));
  s.weightsModified = true;
}

void PaintSession::endStroke(ViewerState& s) {
  if (!stroking_) return;
  stroking_ = false;
  std::map<Key, std::vector<paint::VertexChange>> parts;
  for (auto& [key, changes] : stroke_)
    if (!changes.all().empty()) parts[key] = changes.take();
  record(s, std::string(paint::brushModeName(s.paint.brush.mode)) + " " + strokeJoint_, std::move(parts));
}

void PaintSession::cancelStroke(ViewerState& s) {
  if (!stroking_) return;
  stroking_ = false;
  for (auto& [key, stroke] : stroke_) {
    Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    const int slotsBefore = prim.influences;
    paint::applyChanges(prim, stroke.all(), true);
    touch(s.doc, key.first, key.second, stroke.all(), slotsBefore);
    stroke.clear();
  }
  weightsChanged(s);
}

size_t PaintSession::applyToAll(ViewerState& s, Operation op) {
  awaitSurface(s);  // its topology, rather than welding the mesh again here
  std::map<Key, std::vector<paint::VertexChange>> parts;
  size_t changed = 0;
  // With a vertex selection, only its vertices change (a smooth still reads their neighbours).
  const bool selection = !s.vertexSelection.empty();
  for (const auto& d : s.draws) {
    const Key key = keyOf(s.doc.model, d);
    if (parts.count(key)) continue;
    const auto chosen = s.vertexSelection.find(key);
    if (selection && chosen == s.vertexSelection.end()) continue;
    Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    std::vector<paint::VertexChange> c;
    switch (op) {
      case Operation::Normalize: c = paint::normalizeAll(prim, s.paint.rules); break;
      case Operation::Prune: c = paint::pruneAll(prim, s.paint.pruneThreshold, s.paint.rules); break;
      case Operation::Limit: c = paint::limitAll(prim, s.paint.limitTo, s.paint.rules); break;
      case Operation::Smooth:
        c = paint::smoothAll(prim, topology(s.doc.model, key.first, key.second), s.paint.smoothIterations, s.paint.rules);
        break;
    }
    if (selection)
      c.erase(std::remove_if(c.begin(), c.end(),
                             [&](const paint::VertexChange& ch) {
                               return ch.vertex >= chosen->second.size() || !chosen->second[ch.vertex];
                             }),
              c.end());
    const int slotsBefore = prim.influences;
    paint::applyChanges(prim, c);
    touch(s.doc, key.first, key.second, c, slotsBefore);
    changed += c.size();
    parts[key] = std::move(c);
  }
  const char* names[] = {"Normalize all", "Prune weights", "Smooth all", "Limit influences"};
  const char* selectedNames[] = {"Normalize selected", "Prune selected", "Smooth selected", "Limit selected"};
  record(s, (selection ? selectedNames : names)[static_cast<int>(op)], std::move(parts));
  if (changed) weightsChanged(s);
  return changed;
}

size_t PaintSession::floodFill(ViewerState& s, const RayHit* island, float value) {
  awaitSurface(s);
  refresh(s);
  std::map<Key, std::vector<paint::VertexChange>> parts;
  size_t changed = 0;
  for (size_t d = 0; d < s.draws.size(); ++d) {
    const int slot = jointSlot(s, d);
    const Key key = keyOf(s.doc.model, s.draws[d]);
    if (slot < 0 || parts.count(key)) continue;
    if (island && (!island->hit || island->part != static_cast<int>(d))) continue;
    // Without an island: the selected vertices when there are any (a primitive with none of
    // them is left alone), else the whole primitive.
    const auto chosen = s.vertexSelection.find(key);
    if (!island && !s.vertexSelection.empty() && chosen == s.vertexSelection.end()) continue;
    Primitive& prim = s.doc.model.meshes[key.first].primitives[key.second];
    const auto& topo = topology(s.doc.model, key.first, key.second);
    std::vector<uint32_t> points;
    if (island) points = paint::island(topo, topo.weld[island->nearestVertex]);
    else if (chosen != s.vertexSelection.end()) {
      for (size_t p = 0; p < topo.points(); ++p)
        if (topo.members[p][0] < chosen->second.size() && chosen->second[topo.members[p][0]]) points.push_back(static_cast<uint32_t>(p));
      if (points.empty()) continue;  // (empty would mean the whole primitive)
    }
    auto c = paint::floodFill(prim, topo, points, static_cast<uint16_t>(slot), value, s.paint.rules);
    const int slotsBefore = prim.influences;
    paint::applyChanges(prim, c);
    touch(s.doc, key.first, key.second, c, slotsBefore);
    changed += c.size();
    parts[key] = std::move(c);
  }
  record(s, std::string(!island && !s.vertexSelection.empty() ? "Fill selected " : "Fill ") + nodeName(s.doc.model, s.selected),
         std::move(parts));
  if (changed) weightsChanged(s);
  return changed;
}

}  // namespace skin::app
