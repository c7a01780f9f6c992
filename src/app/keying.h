#pragma once
// Keyframing in the viewer: keys per joint and channel set from the pose (K: the selected
// joint, Shift+K: every joint), deleted, moved in time, and each channel's interpolation. Every
// operation is one undoable edit of a clip in the document (core/doc/clip_edit.h); keys set
// with no clip open make a new clip, which a save writes as a glTF animation.
#include <string>

#include "app/viewer_state.h"
#include "core/anim/keys.h"

namespace skin::app {

// Sets a key at s.keyTime: the selected joint's ticked channels (s.keyChannels), or every joint's.
Status setKeyNow(ViewerState& s, bool allJoints);
// The selected joint's keys at `time` (its ticked channels) removed.
Status deleteKeysAt(ViewerState& s, int node, float time);
// The joint's keys at `from` (every channel keyed there) moved to `to`.
Status moveKeysAt(ViewerState& s, int node, float from, float to);
// The interpolation of one of a joint's channels in the current clip.
Status setChannelInterpolation(ViewerState& s, int node, AnimPath path, Interpolation interpolation);
// Renames the open clip (one undo step); names must be unique and not empty.
Status renameClip(ViewerState& s, const std::string& name);
// Adds `clip` to the document as one undo step and opens it.
void addClip(ViewerState& s, Animation clip, const std::string& label);
// A name no clip of the model has yet: `base`, else "base 2", "base 3", ...
std::string unusedClipName(const Model& model, const std::string& base);
// After an undo or redo of a clip edit: the open clip, the player's range and the pose follow.
void clipsChanged(ViewerState& s);
// The open clip's keys as a JSON pose sequence (File > Export Keys).
Status exportKeys(const ViewerState& s, const std::string& path);

}  // namespace skin::app
