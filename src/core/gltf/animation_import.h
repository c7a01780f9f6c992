#pragma once
// The importer's animations: samplers (STEP, LINEAR, CUBICSPLINE) and channels. A broken
// animation (keys out of order, a sampler of the wrong width) is dropped with a warning and the
// model still loads.
#include <functional>
#include <string>

#include "core/model.h"

namespace tinygltf {
class Model;
}

namespace skin::gltf {

// `g` has passed validation. Returns a fatal problem (unreadable data) or empty; `warn` takes
// messages without the file prefix.
std::string readAnimations(const tinygltf::Model& g, Model& out, const std::function<void(const std::string&)>& warn);

}  // namespace skin::gltf
