#include "core/doc/document.h"

#include <cstdint>

namespace skin {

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
}

void PoseEdit::undo(Document& doc) const {
  for (size_t i = 0; i < nodes_.size(); ++i) doc.pose.local[nodes_[i]] = before_[i];
}

void History::record(std::unique_ptr<Edit> edit) {
  if (!edit) return;
  edits_.resize(next_);
  if (saved_ > next_) saved_ = SIZE_MAX;  // the saved state was in the dropped redo branch
  edits_.push_back(std::move(edit));
  ++next_;
  if (edits_.size() > limit_) {
    edits_.erase(edits_.begin());
    --next_;
    saved_ = saved_ == 0 || saved_ == SIZE_MAX ? SIZE_MAX : saved_ - 1;
  }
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
