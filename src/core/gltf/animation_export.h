#pragma once
// Writing the model's animations into glTF: the clips made in skinlab (Animation::fileIndex -1:
// recorded keys, retargeted motion) and the file's clips whose keys were edited. Both writers
// share the checks and the layout: exportGltf writes every clip, saveEdited only the new and
// edited ones and keeps the file's other animations as they are.
//
// What a written clip holds, by glTF's rules:
// - only the channels whose sampler has keys, and only the samplers they use (renumbered);
//   two channels on one node and path (glTF forbids it) keep the last, as sampling applies it;
// - key times finite and strictly increasing, values finite and as many as the keys need
//   (x3 with the in/out tangents of CUBICSPLINE): otherwise the save is refused, naming the clip;
// - rotations of STEP and LINEAR samplers normalised, those not unit within 1e-6 (the others stay
//   bit for bit, so a clip saved again is the same; CUBICSPLINE keys and tangents as they are:
//   normalising a value would bend the curve its tangents describe; samplers normalise after);
// - outputs float VEC3 (translation, scale), VEC4 (rotation), SCALAR (weights, one per target
//   and key), inputs float SCALAR with min and max.
// A clip with no keys at all is not written (glTF needs one channel); the report says so.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gltf/new_data.h"
#include "core/model.h"
#include "core/util/result.h"

namespace skin {

struct GltfSampler {
  std::string interpolation;  // "LINEAR", "STEP", "CUBICSPLINE"
  std::vector<float> input;   // key times
  std::vector<float> output;  // values as written
  std::string outputType;     // "VEC3", "VEC4", "SCALAR"
  int components = 1;         // floats per output element
};

struct GltfChannel {
  int sampler = -1;  // into GltfAnimation::samplers
  int node = -1;
  std::string path;  // "translation", "rotation", "scale", "weights"
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfSampler> samplers;
  std::vector<GltfChannel> channels;  // empty: the clip has no keys and is not written
};

// `clip` of `model` as glTF stores it, or an error that names the clip and the channel.
Result<GltfAnimation> toGltfAnimation(const Model& model, const Animation& clip);

// What saveEdited did with the animations.
struct AnimationSave {
  // One per model.animations: the clip's index in the written file's `animations`, -1 when it
  // was not written (no keys). After a save, give each clip this index and clear `edited`
  // (markAnimationsSaved), or the next save appends the new clips again.
  std::vector<int> fileIndex;
  std::vector<std::string> notes;  // for SaveReport::notes
};

// saveEdited's part, on the source's JSON: new clips appended, edited file clips' samplers and
// channels replaced (their name updated, extras and extensions kept), every other animation of
// the file untouched; nodes with `matrix` that a written clip animates become TRS (Node::rest).
// The keys go into `added`. A clip whose fileIndex is not in the file, or is claimed by an
// earlier clip of the model, is written as a new one. An edited file clip left with no keys is
// removed from the file (later animations move down one; `fileIndex` says where each went).
Result<AnimationSave> writeAnimations(nlohmann::ordered_json& doc, const Model& model, NewData& added);

// The model after a save that reported `fileIndex` (AnimationSave::fileIndex, or exportGltf's):
// each clip knows its place in the file, and none counts as edited.
void markAnimationsSaved(Model& model, const std::vector<int>& fileIndex);

}  // namespace skin
