#pragma once
// Undoable changes of the document's clips (model.animations): a key operation on one clip, and
// a clip added (keys on a model without one, retargeted motion). Each keeps only what it
// changed, per channel, so an edit of one key of a 1000-frame mocap clip stores that channel,
// not the clip.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.h"

namespace skin {

class ClipEdit final : public Edit {
 public:
  // One channel (node, path) as it was and as it becomes; no sampler: the channel is absent.
  struct ChannelState {
    int node = -1;
    AnimPath path = AnimPath::Translation;
    std::optional<AnimSampler> before, after;
  };
  ClipEdit(std::string label, int clip, std::vector<ChannelState> channels);
  // The edit taking clip `clip` from `before` to `after` (the same clip, edited with
  // core/anim/keys.h); null when no channel differs.
  static std::unique_ptr<ClipEdit> between(std::string label, int clip, const Animation& before, const Animation& after);
  EditKind kind() const override { return EditKind::Animations; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override { apply(doc, false); }
  void undo(Document& doc) const override { apply(doc, true); }
  int clip() const { return clip_; }

 private:
  void apply(Document& doc, bool undo) const;
  std::string label_;
  int clip_;
  std::vector<ChannelState> channels_;
};

// A new clip at the end of model.animations; undo removes it again.
class AddClipEdit final : public Edit {
 public:
  AddClipEdit(std::string label, Animation clip) : label_(std::move(label)), clip_(std::move(clip)) {}
  EditKind kind() const override { return EditKind::Animations; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override;
  void undo(Document& doc) const override;

 private:
  std::string label_;
  Animation clip_;
};

// A clip's name, before and after (the name a save gives its glTF animation).
class RenameClipEdit final : public Edit {
 public:
  RenameClipEdit(int clip, std::string before, std::string after)
      : label_("Rename clip to \"" + after + "\""), clip_(clip), before_(std::move(before)), after_(std::move(after)) {}
  EditKind kind() const override { return EditKind::Animations; }
  const std::string& label() const override { return label_; }
  void redo(Document& doc) const override { apply(doc, after_); }
  void undo(Document& doc) const override { apply(doc, before_); }

 private:
  void apply(Document& doc, const std::string& name) const;
  std::string label_;
  int clip_;
  std::string before_, after_;
};

}  // namespace skin
