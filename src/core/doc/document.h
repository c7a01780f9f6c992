#pragma once
// The open document: the model, the pose the user is editing, and the history of edits. The
// viewer changes the pose only through edits, so every change can be undone.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model.h"
#include "core/paint/brush.h"
#include "core/rig/pose.h"

namespace skin {

// Vertices of one mesh primitive whose influences changed: the GPU re-uploads only these.
struct WeightTouch {
  int mesh = -1, primitive = -1;
  uint32_t first = 0, last = 0;  // inclusive range of vertex indices
  bool layoutChanged = false;    // the primitive's slot count grew: upload it whole
};

// What changed in a document, for the mirrors that follow it (the GPU model, the comparison,
// the posed surface the brush works on; after polyscope's managed buffers): each kind of change
// has the serial of its latest occurrence, and a mirror keeps the serial it last synced at and
// asks what changed since. Serials come from one process-wide counter, so a mirror that saw one
// document sees a new document as changed in every way.
enum class Change : uint8_t { Model, Pose, Weights, Animations };
constexpr size_t kChangeKinds = 4;

class ChangeLog {
 public:
  ChangeLog();  // a new document: every kind has just changed
  void mark(Change kind);
  uint64_t latest() const { return latest_; }
  // Whether `kind` changed after a mirror synced at `seen` (a serial from latest()).
  bool since(Change kind, uint64_t seen) const { return last_[static_cast<size_t>(kind)] > seen; }
  // Whether any kind changed after `seen`.
  bool anySince(uint64_t seen) const { return latest_ > seen; }

 private:
  std::array<uint64_t, kChangeKinds> last_{};
  uint64_t latest_ = 0;
};

struct Document {
  Model model;
  Pose pose;
  std::vector<WeightTouch> touched;  // drained by whoever mirrors the weights (the GPU model)
  ChangeLog changes;                 // edits mark what they change
};

// What an edit changes: the mirrors of the document (the GPU, the comparison, the unsaved
// flags) react by kind.
enum class EditKind { Pose, Weights, Animations };
constexpr size_t kEditKinds = 3;

// One undoable change. Edits keep what they need to go both ways (before and after values),
// so undo and redo never recompute anything.
class Edit {
 public:
  virtual ~Edit() = default;
  virtual EditKind kind() const = 0;
  virtual const std::string& label() const = 0;
  virtual void redo(Document& doc) const = 0;
  virtual void undo(Document& doc) const = 0;
};

// Local transforms of some nodes, before and after: a joint rotation, an IK drag over a chain,
// a reset to rest or to bind pose.
class PoseEdit final : public Edit {
 public:
  PoseEdit(std::string label, std::vector<int> nodes, std::vector<Trs> before, std::vector<Trs> after);
  // The edit that takes `doc.pose` to `target` on the nodes where they differ; null when none.
  static std::unique_ptr<PoseEdit> between(std::string label, const Pose& current, const Pose& target);
  EditKind kind() const override { return EditKind::Pose; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override;
  void undo(Document& doc) const override;
  size_t size() const { return nodes_.size(); }

 private:
  std::string label_;
  std::vector<int> nodes_;
  std::vector<Trs> before_, after_;
};

// Influences of some vertices of one primitive, before and after: a brush stroke, a flood fill,
// a whole-mesh operation. Several primitives: several edits in a group.
class WeightEdit final : public Edit {
 public:
  struct Part {
    int mesh = -1, primitive = -1;
    std::vector<paint::VertexChange> changes;
  };
  WeightEdit(std::string label, std::vector<Part> parts);
  EditKind kind() const override { return EditKind::Weights; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override { apply(doc, false); }
  void undo(Document& doc) const override { apply(doc, true); }
  size_t vertexCount() const;

 private:
  void apply(Document& doc, bool undo) const;
  std::string label_;
  std::vector<Part> parts_;
};

// Records where changes land, for the GPU (used by WeightEdit and by live painting).
void touch(Document& doc, int mesh, int primitive, const std::vector<paint::VertexChange>& changes, int slotsBefore);

// Undo and redo over edits. A drag gesture is one step: begin it, let the tool change the pose
// freely while dragging, and commit once at release.
class History {
 public:
  explicit History(size_t limit = 500) : limit_(limit) {}

  // Applies `edit` and records it; a new edit drops whatever could have been redone.
  void perform(Document& doc, std::unique_ptr<Edit> edit);
  // Records an edit whose effect is already in the document (the end of a drag).
  void record(std::unique_ptr<Edit> edit);

  bool undo(Document& doc);
  bool redo(Document& doc);
  bool canUndo() const { return next_ > 0; }
  bool canRedo() const { return next_ < edits_.size(); }
  size_t undoCount() const { return next_; }
  size_t redoCount() const { return edits_.size() - next_; }
  std::string undoLabel() const { return canUndo() ? edits_[next_ - 1]->label() : ""; }
  std::string redoLabel() const { return canRedo() ? edits_[next_]->label() : ""; }
  // What the last undo or redo changed (nullopt when it did nothing).
  std::optional<EditKind> undoKind() const { return canUndo() ? std::optional(edits_[next_ - 1]->kind()) : std::nullopt; }
  std::optional<EditKind> redoKind() const { return canRedo() ? std::optional(edits_[next_]->kind()) : std::nullopt; }
  // True when edits were made since the last markSaved() (an undo back to it counts as clean).
  bool modified() const { return next_ != saved_; }
  void markSaved() { saved_ = next_; }
  // The same for one kind of edit (the pose file and the model file are saved apart): true when
  // an edit of that kind lies between the state last saved and now.
  bool modified(EditKind kind) const;
  void markSaved(EditKind kind) { savedKind_[static_cast<size_t>(kind)] = next_; }

 private:
  std::vector<std::unique_ptr<Edit>> edits_;
  size_t next_ = 0;    // edits_[0, next_) are applied
  size_t saved_ = 0;   // next_ when last saved; SIZE_MAX once that state can no longer be reached
  std::array<size_t, kEditKinds> savedKind_{};  // the same per kind
  size_t limit_;
};

}  // namespace skin
