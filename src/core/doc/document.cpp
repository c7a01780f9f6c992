#include "core/doc/document.h"

#include <algorithm>
#include <atomic>
#include <cstdint>

namespace skin {

namespace {
uint64_t nextSerial() {
  static std::atomic<uint64_t> serial{0};
  return ++serial;
}
}  // namespace

ChangeLog::ChangeLog() {
  latest_ = nextSerial();
  last_.fill(latest_);
}

void ChangeLog::mark(Change kind) {
  latest_ = nextSerial();
  last_[static_cast<size_t>(kind)] = latest_;
}

PoseEdit::PoseEdit(std::string label, std::vector<int> nodes, std::vector<Trs> before, std::vector<Trs> after)
    : label_(std::move(label)), nodes_(std::move(nodes)), before_(std::move(before)), after_(std::move(after)) {}

std::unique_ptr<PoseEdit> PoseEdit::between(std::string label, const Pose& current, const Pose& target) {
  std::vector<int> nodes;
  std::vector<Trs> before, after;
  for (size_t n = 0; n < current.local.size() && n < target.local.size(); ++n)
    if (!(current.local[n] == target.local[n])) {
      nodes.push_back(static_cast<int>(n));
      before.push_back(current.local[n]);
      after.push_back(target.local[n]);
    }
  if (nodes.empty()) return nullptr;
  return std::make_unique<PoseEdit>(std::move(label), std::move(nodes), std::move(before), std::move(after));
}

void PoseEdit::redo(Document& doc) const {
  for (size_t i = 0; i < nodes_.size(); ++i) doc.pose.local[nodes_[i]] = after_[i];
  doc.changes.mark(Change::Pose);
}

void PoseEdit::undo(Document& doc) const {
  for (size_t i = 0; i < nodes_.size(); ++i) doc.pose.local[nodes_[i]] = before_[i];
  doc.changes.mark(Change::Pose);
}

WeightEdit::WeightEdit(std::string label, std::vector<Part> parts) : label_(std::move(label)), parts_(std::move(parts)) {}

size_t WeightEdit::vertexCount() const {
  size_t n = 0;
  for (const auto& p : parts_) n += p.changes.size();
  return n;
}

void WeightEdit::apply(Document& doc, bool undo) const {
  for (const auto& part : parts_) {
    Primitive& prim = doc.model.meshes[part.mesh].primitives[part.primitive];
    const int slots = prim.influences;
    paint::applyChanges(prim, part.changes, undo);
    touch(doc, part.mesh, part.primitive, part.changes, slots);
  }
}

void touch(Document& doc, int mesh, int primitive, const std::vector<paint::VertexChange>& changes, int slotsBefore) {
  if (changes.empty()) return;
  // One range per cluster of changed vertices, split where a gap is wider than kGap: a mirrored
  // dab (two sides far apart in the vertex order) uploads its two patches, not what lies between.
  constexpr uint32_t kGap = 256;
  const Primitive& prim = doc.model.meshes[mesh].primitives[primitive];
  WeightTouch t;
  t.mesh = mesh;
  t.primitive = primitive;
  t.layoutChanged = prim.influences != slotsBefore;
  doc.changes.mark(Change::Weights);
  // Most of the primitive (automatic weights, an operation on everything): one range over all
  // of it, which the GPU side uploads into new storage at once rather than cluster by cluster.
  if (2 * changes.size() >= prim.vertexCount()) {
    t.first = 0;
    t.last = static_cast<uint32_t>(prim.vertexCount() - 1);
    doc.touched.push_back(t);
    return;
  }
  std::vector<uint32_t> vertices;
  vertices.reserve(changes.size());
  for (const auto& c : changes) vertices.push_back(c.vertex);
  std::sort(vertices.begin(), vertices.end());
  t.first = t.last = vertices.front();
  for (uint32_t v : vertices) {
    if (v > t.last + kGap) {
      doc.touched.push_back(t);
      t.first = v;
    }
    t.last = v;
  }
  doc.touched.push_back(t);
}

void History::record(std::unique_ptr<Edit> edit) {
  if (!edit) return;
  // A saved state in the dropped redo branch can no longer be reached; per kind it is the
  // current state again when the dropped edits between here and there were of other kinds.
  if (saved_ > next_) saved_ = SIZE_MAX;
  for (size_t k = 0; k < kEditKinds; ++k) {
    size_t& saved = savedKind_[k];
    if (saved == SIZE_MAX || saved <= next_) continue;
    bool dropsThatKind = false;
    for (size_t i = next_; i < saved; ++i) dropsThatKind |= edits_[i]->kind() == static_cast<EditKind>(k);
    saved = dropsThatKind ? SIZE_MAX : next_;
  }
  edits_.resize(next_);
  edits_.push_back(std::move(edit));
  ++next_;
  if (edits_.size() > limit_) {
    // The oldest edit goes: a state saved before it can no longer be reached.
    edits_.erase(edits_.begin());
    --next_;
    auto shift = [](size_t& saved) { saved = saved == 0 || saved == SIZE_MAX ? SIZE_MAX : saved - 1; };
    shift(saved_);
    for (size_t& k : savedKind_) shift(k);
  }
}

bool History::modified(EditKind kind) const {
  const size_t saved = savedKind_[static_cast<size_t>(kind)];
  if (saved == SIZE_MAX) return true;
  for (size_t i = std::min(saved, next_); i < std::max(saved, next_); ++i)
    if (edits_[i]->kind() == kind) return true;
  return false;
}

void History::perform(Document& doc, std::unique_ptr<Edit> edit) {
  if (!edit) return;
  edit->redo(doc);
  record(std::move(edit));
}

bool History::undo(Document& doc) {
  if (!canUndo()) return false;
  edits_[--next_]->undo(doc);
  return true;
}

bool History::redo(Document& doc) {
  if (!canRedo()) return false;
  edits_[next_++]->redo(doc);
  return true;
}

}  // namespace skin
