#pragma once
// Wavefront OBJ in the contract other tools compare against (../shared/reference):
//   one `o node<N>_prim<P>` per skinned (node, primitive), in the order given;
//   `v x y z` per vertex in accessor order, 9 significant digits; `vn` unit normals where the
//   primitive has normals; `f` triangles with 1-based indices over all `v` lines of the file.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/skinning/skin_model.h"
#include "core/util/result.h"

namespace skin {

std::string formatObj(const Model& model, const std::vector<SkinnedDraw>& draws,
                      const std::vector<DeformedPrimitive>& deformed);

// Writes atomically: a temporary file in the same folder, flushed, then renamed over `path`.
Status writeFileAtomic(const std::string& path, const std::string& contents);

}  // namespace skin
