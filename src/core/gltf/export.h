#pragma once
// Writes a skinlab Model as glTF 2.0 (.glb when the path ends in .glb, else .gltf with an
// embedded buffer). Used for the rigs the project generates; saving edited files while keeping
// everything else they hold is the weight-painting issue's exporter.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

// Atomic: nothing at `path` changes unless the whole file was written. Animations are laid out
// and checked as animation_export.h says (a clip with non-increasing times refuses the save);
// `animationFileIndex` gets each clip's index in the file's animations (-1: no keys, not
// written), for markAnimationsSaved when the model lives on with the file as its source.
Status exportGltf(const Model& model, const std::string& path, std::vector<int>* animationFileIndex = nullptr);

}  // namespace skin
