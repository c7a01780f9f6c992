#include "core/doc/clip_edit.h"

#include <algorithm>

#include "core/anim/keys.h"

namespace skin {
namespace {

std::optional<AnimSampler> samplerOf(const Animation& clip, int node, AnimPath path) {
  const int c = findChannel(clip, node, path);
  if (c < 0) return std::nullopt;
  return clip.samplers[clip.channels[c].sampler];
}

bool same(const std::optional<AnimSampler>& a, const std::optional<AnimSampler>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->interpolation == b->interpolation && a->width == b->width && a->times == b->times && a->values == b->values;
}

// Puts `state` as channel (node, path) of `clip`: replaced, added, or removed.
void put(Animation& clip, int node, AnimPath path, const std::optional<AnimSampler>& state) {
  const int c = findChannel(clip, node, path);
  if (c >= 0) {
    // Its own sampler (others may share the file's), then the new contents or nothing.
    const int sampler = clip.channels[c].sampler;
    const bool shared = std::count_if(clip.channels.begin(), clip.channels.end(),
                                      [&](const AnimChannel& ch) { return ch.sampler == sampler; }) > 1;
    if (state) {
      if (shared) {
        clip.samplers.push_back(*state);
        clip.channels[c].sampler = static_cast<int>(clip.samplers.size()) - 1;
      } else {
        clip.samplers[sampler] = *state;
      }
      return;
    }
    clip.channels.erase(clip.channels.begin() + c);
    if (!shared) {
      clip.samplers.erase(clip.samplers.begin() + sampler);
      for (auto& ch : clip.channels)
        if (ch.sampler > sampler) --ch.sampler;
    }
    return;
  }
  if (!state) return;
  clip.samplers.push_back(*state);
  clip.channels.push_back({node, path, static_cast<int>(clip.samplers.size()) - 1});
}

}  // namespace

ClipEdit::ClipEdit(std::string label, int clip, std::vector<ChannelState> channels)
    : label_(std::move(label)), clip_(clip), channels_(std::move(channels)) {}

std::unique_ptr<ClipEdit> ClipEdit::between(std::string label, int clip, const Animation& before, const Animation& after) {
  std::vector<ChannelState> changed;
  auto consider = [&](int node, AnimPath path) {
    for (const auto& c : changed)
      if (c.node == node && c.path == path) return;
    ChannelState st{node, path, samplerOf(before, node, path), samplerOf(after, node, path)};
    if (!same(st.before, st.after)) changed.push_back(std::move(st));
  };
  for (const auto& c : before.channels) consider(c.node, c.path);
  for (const auto& c : after.channels) consider(c.node, c.path);
  if (changed.empty()) return nullptr;
  return std::make_unique<ClipEdit>(std::move(label), clip, std::move(changed));
}

void ClipEdit::apply(Document& doc, bool undo) const {
  if (clip_ < 0 || clip_ >= static_cast<int>(doc.model.animations.size())) return;
  Animation& clip = doc.model.animations[clip_];
  for (const auto& c : channels_) put(clip, c.node, c.path, undo ? c.before : c.after);
  updateRange(clip);
  clip.edited = true;  // even back at the loaded keys: rewriting them is harmless
  doc.changes.mark(Change::Animations);
}

void AddClipEdit::redo(Document& doc) const {
  doc.model.animations.push_back(clip_);
  doc.changes.mark(Change::Animations);
}

void AddClipEdit::undo(Document& doc) const {
  if (!doc.model.animations.empty()) doc.model.animations.pop_back();
  doc.changes.mark(Change::Animations);
}

void RenameClipEdit::apply(Document& doc, const std::string& name) const {
  if (clip_ < 0 || clip_ >= static_cast<int>(doc.model.animations.size())) return;
  doc.model.animations[clip_].name = name;
  doc.model.animations[clip_].edited = true;
  doc.changes.mark(Change::Animations);
}

}  // namespace skin
