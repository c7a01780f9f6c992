#pragma once
// Saving a painted model: the source file written again with the skin attributes of every
// skinned primitive (JOINTS_n/WEIGHTS_n, as many sets as the vertices now need) taken from the
// model, and everything else as the file had it: nodes, materials, textures, animations, morph
// targets, extras and extensions skinlab does not understand, kept in the JSON untouched. The
// replaced attributes' old data stays in the buffers, unreferenced.
//
// - .glb: one BIN chunk; other buffers and external images are embedded into it.
// - .gltf in the source's folder: external files stay referenced as they are; the new data goes
//   in a data URI buffer. Elsewhere: external buffers and images are embedded as data URIs, so
//   the file does not depend on where it was copied from.
// Weights are written as float, joints as unsigned short, summing to 1. The write is atomic.
#include <string>

#include "core/model.h"
#include "core/util/result.h"

namespace skin {

Status saveEdited(const std::string& source, const Model& model, const std::string& out);

}  // namespace skin
